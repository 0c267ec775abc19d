// sbn-table export: each format read back independently gives the loader's floats bit for bit.
#include <gtest/gtest.h>

#include <cstdlib>
#include <nlohmann/json.hpp>
#include <sstream>

#include "table_fixtures.h"
#include "tables/table_bin.h"

namespace sbn::test {
namespace {

std::string tool() { return SBN_TABLE_EXE; }

struct Exported {
  ScratchDir dir;
  LoadedTable table;  // what the loader reads from the .bin
  std::string bytes;  // the exported file
};

Exported export_as(const std::string& format, Encoding encoding, uint32_t n = 100) {
  Exported e{scratch_dir(), {}, {}};
  std::string bin = (e.dir / "t.bin").string(), out = (e.dir / ("t." + format)).string(), log;
  write_table_bin(bin, fibonacci_table(n, encoding));
  TableLoad load = load_table(bin);
  EXPECT_TRUE(load.ok()) << load.message;
  e.table = load.table;
  EXPECT_EQ(run_command(tool() + " export --format " + format + " " + bin + " --out " + out, &log), 0) << log;
  EXPECT_EQ(log, "");
  e.bytes = read_text(out);
  return e;
}

TEST(Export, CsvReadsBackBitForBit) {
  for (Encoding enc : {Encoding::Float32, Encoding::Oct32}) {
    Exported e = export_as("csv", enc);
    std::istringstream in(e.bytes);
    std::string line;
    ASSERT_TRUE(std::getline(in, line));
    EXPECT_EQ(line, "x,y,z");
    std::vector<float> got;
    while (std::getline(in, line)) {
      const char* p = line.c_str();
      for (int k = 0; k < 3; ++k) {
        char* end;
        got.push_back(std::strtof(p, &end));
        ASSERT_EQ(*end, k < 2 ? ',' : '\0') << line;
        p = end + 1;
      }
    }
    ASSERT_EQ(got.size(), e.table.xyz.size());
    for (size_t i = 0; i < got.size(); ++i) ASSERT_EQ(bits(got[i]), bits(e.table.xyz[i])) << "float " << i;
  }
}

TEST(Export, JsonReadsBackBitForBit) {
  Exported e = export_as("json", Encoding::Oct32);
  nlohmann::json j = nlohmann::json::parse(e.bytes);  // an independent parser
  EXPECT_EQ(j.at("n"), 100);
  EXPECT_EQ(j.at("qs").get<double>(), e.table.qs);
  EXPECT_EQ(j.at("encoding"), "oct32");
  char sum[24];
  std::snprintf(sum, sizeof sum, "0x%016llx", static_cast<unsigned long long>(e.table.checksum));
  EXPECT_EQ(j.at("checksum"), sum);
  EXPECT_EQ(j.at("progressive"), false);
  ASSERT_EQ(j.at("points").size(), 100u);
  for (size_t i = 0; i < 100; ++i) {
    ASSERT_EQ(j["points"][i].size(), 3u);
    for (size_t k = 0; k < 3; ++k)
      ASSERT_EQ(bits(float(j["points"][i][k].get<double>())), bits(e.table.xyz[3 * i + k])) << i;
  }
}

// The .bin's progressive flag survives the export (a reader of the JSON alone needs it).
TEST(Export, JsonKeepsTheProgressiveFlag) {
  auto dir = scratch_dir();
  Table t = fibonacci_table(16);
  t.progressive = true;
  write_table_bin((dir / "p.bin").string(), t);
  std::string out;
  ASSERT_EQ(run_command(tool() + " export --format json " + (dir / "p.bin").string() + " --out -", &out), 0) << out;
  EXPECT_EQ(nlohmann::json::parse(out).at("progressive"), true);
}

// --out - writes to stdout, the same bytes as a file gets, and leaves no file named "-".
TEST(Export, DashWritesStdout) {
  for (const char* format : {"csv", "json", "npy"}) {
    Exported e = export_as(format, Encoding::Float32, 20);
    std::string bin = (e.dir / "t.bin").string(), stdout_bytes = (e.dir / "stdout").string(), log;
    ASSERT_EQ(run_command("cd " + e.dir.string() + " && " + tool() + " export --format " + format + " " + bin +
                              " --out - > " + stdout_bytes,
                          &log),
              0)
        << log;
    EXPECT_EQ(read_text(stdout_bytes), e.bytes) << format;
    EXPECT_FALSE(std::filesystem::exists(e.dir / "-"));
  }
}

TEST(Export, NpyFollowsTheNumpyFormat) {
  Exported e = export_as("npy", Encoding::Float32, 1000);
  const std::string& b = e.bytes;
  ASSERT_GE(b.size(), 10u);
  EXPECT_EQ(b.substr(0, 8), std::string("\x93NUMPY\x01\x00", 8));
  size_t header_len = uint8_t(b[8]) | size_t(uint8_t(b[9])) << 8;
  EXPECT_EQ((10 + header_len) % 64, 0u);  // data aligned as numpy writes it
  std::string header = b.substr(10, header_len);
  EXPECT_EQ(header.rfind("{'descr': '<f4', 'fortran_order': False, 'shape': (1000, 3), }", 0), 0u) << header;
  EXPECT_EQ(header.back(), '\n');
  ASSERT_EQ(b.size(), 10 + header_len + 1000 * 12);
  // The host here is little-endian, so the data bytes are the floats themselves.
  EXPECT_EQ(std::memcmp(b.data() + 10 + header_len, e.table.xyz.data(), 1000 * 12), 0);
}

TEST(Export, BadUsageAndBadInputAreOneLineExitTwoAndWriteNothing) {
  auto dir = scratch_dir();
  std::string bin = (dir / "t.bin").string(), out = (dir / "t.csv").string(), log;
  write_table_bin(bin, fibonacci_table(8));
  EXPECT_EQ(run_command(tool() + " export --format xml " + bin + " --out " + out, &log), 2);
  EXPECT_EQ(log, "sbn-table: --format: unknown format 'xml' (expected csv, json or npy)\n");
  EXPECT_EQ(run_command(tool() + " export " + bin + " --out " + out, &log), 2);
  EXPECT_EQ(log, "sbn-table: export needs --format csv, json or npy\n");
  EXPECT_EQ(run_command(tool() + " export --format csv " + bin, &log), 2);
  EXPECT_EQ(log, "sbn-table: export needs --out OUT\n");
  EXPECT_EQ(run_command(tool() + " dump --format csv " + bin, &log), 2);
  EXPECT_EQ(log, "sbn-table: --format and --out belong to export\n");
  write_text(dir / "bad.bin", "SBNT");
  EXPECT_EQ(run_command(tool() + " export --format csv " + (dir / "bad.bin").string() + " --out " + out, &log), 2);
  EXPECT_EQ(log, "sbn-table: " + (dir / "bad.bin").string() + ": truncated: file has 4 bytes, header needs 56\n");
  EXPECT_EQ(run_command(tool() + " export --format csv " + bin + " --out " + (dir / "no/such/dir.csv").string(), &log),
            2);
  EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 1) << log;
  // Nothing was written: no output, no temporary file.
  size_t files = 0;
  for (const auto& f : std::filesystem::directory_iterator(dir.string()))
    files += f.path().filename() != "t.bin" && f.path().filename() != "bad.bin";
  EXPECT_EQ(files, 0u);
}

TEST(Export, ReplacesAnExistingFileWhole) {
  auto dir = scratch_dir();
  std::string bin = (dir / "t.bin").string(), out = (dir / "t.csv").string(), log;
  write_table_bin(bin, fibonacci_table(4));
  write_text(out, std::string(100000, 'x'));  // longer than the export: no stale tail may remain
  ASSERT_EQ(run_command(tool() + " export --format csv " + bin + " --out " + out, &log), 0) << log;
  std::string text = read_text(out);
  EXPECT_EQ(text.rfind("x,y,z\n", 0), 0u);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 5);
}

}  // namespace
}  // namespace sbn::test
