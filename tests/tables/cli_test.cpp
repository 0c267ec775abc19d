// sbn-table as users run it: exit codes, one-line errors, dump format.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "table_fixtures.h"
#include "tables/manifest.h"
#include "tables/table_bin.h"

namespace sbn::test {
namespace {

std::string tool() { return SBN_TABLE_EXE; }

TEST(Cli, HelpExitsZero) {
  std::string out;
  EXPECT_EQ(run_command(tool() + " --help", &out), 0);
  EXPECT_NE(out.find("usage: sbn-table verify FILE..."), std::string::npos);
}

TEST(Cli, BadUsageIsOneLineAndExitTwo) {
  std::string out;
  EXPECT_EQ(run_command(tool(), &out), 2);
  EXPECT_EQ(out, "sbn-table: missing command: verify, dump, export, regenerate or merge (see --help)\n");
  EXPECT_EQ(run_command(tool() + " frobnicate", &out), 2);
  EXPECT_EQ(out, "sbn-table: unknown command 'frobnicate' (expected verify, dump, export, regenerate or merge)\n");
  EXPECT_EQ(run_command(tool() + " verify --bogus x", &out), 2);
  EXPECT_EQ(out, "sbn-table: unknown option --bogus (see --help)\n");
}

TEST(Cli, VerifyAcceptsGoodFilesAndRejectsBadOnes) {
  auto dir = scratch_dir();
  write_table_set(dir.string(), {{fibonacci_table(64)}}, {"sbn-bake --out x", "sbn-bake test", "spherical blue noise"});
  std::string bin = (dir / "sbn_0064.bin").string(), manifest = (dir / "manifest.json").string(), out;
  EXPECT_EQ(run_command(tool() + " verify " + bin + " " + manifest, &out), 0) << out;
  EXPECT_NE(out.find(bin + ": ok (N=64, float32, checksum 0x"), std::string::npos) << out;
  EXPECT_NE(out.find(manifest + ": ok (1 tables)"), std::string::npos) << out;

  std::string bytes = read_text(bin);
  write_text(dir / "short.bin", bytes.substr(0, 100));
  EXPECT_EQ(run_command(tool() + " verify " + (dir / "short.bin").string() + " " + bin, &out), 2);
  EXPECT_NE(
      out.find("sbn-table: " + (dir / "short.bin").string() + ": truncated: file has 100 bytes, header says 824\n"),
      std::string::npos)
      << out;
  EXPECT_NE(out.find(bin + ": ok"), std::string::npos) << out;  // later files are still checked
}

TEST(Cli, DumpPrintsOnePointPerLine) {
  auto dir = scratch_dir();
  Table t = fibonacci_table(3);
  write_table_bin((dir / "t.bin").string(), t);
  std::string out;
  ASSERT_EQ(run_command(tool() + " dump " + (dir / "t.bin").string(), &out), 0);
  std::string expect;
  char line[128];
  for (int i = 0; i < 3; ++i) {
    std::snprintf(line, sizeof line, "%.9g %.9g %.9g\n", t.xyz[3 * i], t.xyz[3 * i + 1], t.xyz[3 * i + 2]);
    expect += line;
  }
  EXPECT_EQ(out, expect);
  EXPECT_EQ(run_command(tool() + " dump /nonexistent.bin", &out), 2);
  EXPECT_EQ(out, "sbn-table: /nonexistent.bin: cannot open file\n");
}

// regenerate: stale or missing derived files come back byte for byte from the .bin files; a
// damaged .bin is refused (exit 2, one line) and nothing changes; twice gives the same bytes.
TEST(Cli, RegenerateRewritesDerivedFilesFromTheBins) {
  auto dir = scratch_dir();
  const TableSetOptions options{"sbn-bake --out x", "sbn-bake test", "spherical blue noise"};
  Table progressive = fibonacci_table(48);
  progressive.progressive = true;
  write_table_set(dir.string(), {{fibonacci_table(64)}, {progressive}}, options);
  std::map<std::string, std::string> fresh;
  for (const auto& f : std::filesystem::directory_iterator(dir.string()))
    if (f.path().filename().string()[0] != '.') fresh[f.path().filename().string()] = read_text(f.path());
  ASSERT_EQ(fresh.size(), 2 * 4 + 2u);
  std::filesystem::remove(dir / "sbn_0064.wgsl");
  write_text(dir / "sbn_0064.h", "stale");
  write_text(dir / "sbn_tables.h", "stale");
  std::string out;
  ASSERT_EQ(run_command(tool() + " regenerate " + dir.string(), &out), 0) << out;
  EXPECT_EQ(out, dir.string() + ": regenerated the derived files of 2 tables\n");
  for (const auto& [name, bytes] : fresh) EXPECT_EQ(read_text(dir / name), bytes) << name;
  ASSERT_EQ(run_command(tool() + " regenerate " + dir.string(), &out), 0) << out;
  for (const auto& [name, bytes] : fresh) EXPECT_EQ(read_text(dir / name), bytes) << name;

  std::string bin = fresh.at("sbn_0064.bin");
  bin[70] ^= 1;
  write_text(dir / "sbn_0064.bin", bin);
  write_text(dir / "sbn_0064.h", "stale");
  EXPECT_EQ(run_command(tool() + " regenerate " + dir.string(), &out), 2);
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
  EXPECT_NE(out.find("sbn_0064.bin: sha256 differs"), std::string::npos) << out;
  EXPECT_EQ(read_text(dir / "sbn_0064.h"), "stale");  // nothing was changed
  EXPECT_EQ(run_command(tool() + " regenerate " + (dir / "nowhere").string(), &out), 2);
  EXPECT_EQ(run_command(tool() + " regenerate", &out), 2);
}

}  // namespace
}  // namespace sbn::test
