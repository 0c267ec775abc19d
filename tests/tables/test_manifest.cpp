// Manifest: deterministic output, read-back, and verification that catches tampering.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include "table_fixtures.h"
#include "tables/manifest.h"
#include "tables/sha256.h"

namespace sbn::test {
namespace {

const TableSetOptions kOptions = {"sbn-bake --out tables", "sbn-bake 0.1.0"};

std::vector<TableSetEntry> sample_set() {
  TableSetEntry a{fibonacci_table(128)}, b{fibonacci_table(64, Encoding::Oct32)};
  a.tuning = {{"candidates", {100.0, 110.5}}, {"iterations", 4000}, {"seconds", 1.25}, {"device", "llvmpipe"}};
  return {a, b};
}

ScratchDir baked() {
  auto dir = scratch_dir();
  write_table_set(dir.string(), sample_set(), kOptions);
  return dir;
}

TEST(Manifest, IdenticalInputsGiveIdenticalBytes) {
  auto first = format_table_set(sample_set(), kOptions);
  auto second = format_table_set(sample_set(), kOptions);
  EXPECT_EQ(first, second);
  std::vector<TableSetEntry> reversed = sample_set();
  std::swap(reversed[0], reversed[1]);
  EXPECT_EQ(first, format_table_set(reversed, kOptions));  // sorted by N, not by input order
  EXPECT_EQ(first.size(), 6u);                              // 2 x (.bin, .h), index, manifest
}

TEST(Manifest, WritesFilesThatMatchTheRendering) {
  auto dir = baked();
  for (const auto& [name, bytes] : format_table_set(sample_set(), kOptions)) EXPECT_EQ(read_text(dir / name), bytes) << name;
}

TEST(Manifest, ReadBackHasEveryField) {
  auto dir = baked();
  Manifest m = read_manifest((dir / "manifest.json").string());
  ASSERT_EQ(m.tables.size(), 2u);
  const ManifestEntry& e = m.tables[1];
  EXPECT_EQ(e.name, "sbn_0128");
  EXPECT_EQ(e.n, 128u);
  EXPECT_EQ(e.law, "inverse-square");
  EXPECT_EQ(e.encoding, "float32");
  EXPECT_EQ(e.qs, 105.25);
  EXPECT_EQ(e.energy, 0.0140101234567);
  EXPECT_DOUBLE_EQ(e.energy_ratio, 0.0140101234567 / (0.8936 * std::pow(128.0, -0.75)));
  EXPECT_EQ(e.bin, "sbn_0128.bin");
  EXPECT_EQ(e.bin_sha256, sha256_hex(read_text(dir / "sbn_0128.bin")));
  EXPECT_EQ(e.header, "sbn_0128.h");
  EXPECT_EQ(e.command, kOptions.command);
  EXPECT_EQ(e.tool_version, kOptions.tool_version);
  EXPECT_EQ(e.tuning.at("iterations"), 4000);
  EXPECT_EQ(m.tables[0].encoding, "oct32");
  EXPECT_EQ(m.index_header, "sbn_tables.h");
}

TEST(Manifest, VerifyPassesOnAFreshSet) {
  auto dir = baked();
  EXPECT_EQ(verify_manifest((dir / "manifest.json").string()), std::vector<std::string>{});
  EXPECT_TRUE(table_set_is_current(dir.string()));
}

TEST(Manifest, VerifyCatchesModifiedBin) {
  auto dir = baked();
  std::string bin = read_text(dir / "sbn_0128.bin");
  bin[60] ^= 1;
  write_text(dir / "sbn_0128.bin", bin);
  auto problems = verify_manifest((dir / "manifest.json").string());
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_EQ(problems[0].rfind("sbn_0128.bin: sha256 mismatch: manifest says ", 0), 0u) << problems[0];
  EXPECT_EQ(problems[1].rfind("sbn_0128.bin: checksum mismatch: stored 0x", 0), 0u) << problems[1];
  EXPECT_FALSE(table_set_is_current(dir.string()));
}

TEST(Manifest, VerifyCatchesHeaderThatDisagreesWithBin) {
  auto dir = baked();
  std::string h = read_text(dir / "sbn_0128.h");
  size_t at = h.find("\n  SBN_TABLE_POINT(") + 19;  // x of the first point
  h.replace(at, h.find(',', at) - at, "0.5");
  write_text(dir / "sbn_0128.h", h);
  auto problems = verify_manifest((dir / "manifest.json").string());
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_EQ(problems[0].rfind("sbn_0128.h: sha256 mismatch", 0), 0u) << problems[0];
  EXPECT_EQ(problems[1], "sbn_0128.h: points differ from sbn_0128.bin");
}

TEST(Manifest, VerifyCatchesMissingFiles) {
  auto dir = baked();
  std::filesystem::remove(dir / "sbn_0064.bin");
  std::filesystem::remove(dir / "sbn_tables.h");
  auto problems = verify_manifest((dir / "manifest.json").string());
  EXPECT_EQ(problems, (std::vector<std::string>{"sbn_0064.bin: missing or unreadable", "sbn_tables.h: missing or unreadable"}));
  std::filesystem::remove(dir / "manifest.json");
  EXPECT_FALSE(table_set_is_current(dir.string()));
}

TEST(Manifest, RejectsDuplicateNamesAndPathsInFileNames) {
  std::vector<TableSetEntry> twice = {{fibonacci_table(64)}, {fibonacci_table(64)}};
  EXPECT_THROW(format_table_set(twice, kOptions), std::invalid_argument);
  auto dir = baked();
  std::string m = read_text(dir / "manifest.json");
  m.replace(m.find("\"sbn_0128.bin\""), 14, "\"../x.bin\"");
  write_text(dir / "manifest.json", m);
  EXPECT_THROW(read_manifest((dir / "manifest.json").string()), std::runtime_error);
}

// Rewrites one piece of the manifest text; the test fails if the piece is not there.
void edit_manifest(const ScratchDir& dir, const std::string& from, const std::string& to) {
  std::string m = read_text(dir / "manifest.json");
  size_t at = m.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  m.replace(at, from.size(), to);
  write_text(dir / "manifest.json", m);
}

// Each of these used to read as something else (n = 4294967328 as 32, 32.5 as 32, ...).
TEST(Manifest, ParsingIsStrict) {
  const std::vector<std::pair<std::string, std::string>> edits = {
      {"\"n\": 128", "\"n\": 4294967424"},
      {"\"n\": 128", "\"n\": 128.5"},
      {"\"n\": 128", "\"n\": -128"},
      {"\"n\": 128", "\"n\": \"128\""},
      {"\"format_version\": 1", "\"format_version\": 1.9"},
      {"\"format_version\": 1", "\"format_version\": true"},
      {"\"tables\": [", "\"tables\": [], \"tables\": ["},
      {"\"qs\": 105.25", "\"qs\": -105.25"},
      {"\"name\": \"sbn_0128\"", "\"name\": \"sbn_0128\", \"name\": \"x\""},
  };
  for (const auto& [from, to] : edits) {
    auto dir = baked();
    edit_manifest(dir, from, to);
    EXPECT_THROW(read_manifest((dir / "manifest.json").string()), std::runtime_error) << to;
    EXPECT_FALSE(verify_manifest((dir / "manifest.json").string()).empty()) << to;
  }
  auto dir = baked();  // "tables" as an object of entries instead of an array
  nlohmann::json j = nlohmann::json::parse(read_text(dir / "manifest.json"));
  j["tables"] = nlohmann::json{{"a", j["tables"][0]}, {"b", j["tables"][1]}};
  write_text(dir / "manifest.json", j.dump(2));
  try {
    read_manifest((dir / "manifest.json").string());
    ADD_FAILURE() << "tables as an object was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("must be an array"), std::string::npos) << e.what();
  }
}

// A header whose sha256 was updated in the manifest along with it: its own macros must
// still agree with the .bin and the manifest.
TEST(Manifest, VerifyChecksTheHeaderMacros) {
  const std::vector<std::pair<std::string, std::string>> edits = {
      {"#define SBN_0128_QS 105.25\n", "#define SBN_0128_QS 105.5\n"},
      {"#define SBN_0128_ENERGY 0.0140101234567\n", "#define SBN_0128_ENERGY 0.5\n"},
      {"#define SBN_0128_CHECKSUM_LO 0x", "#define SBN_0128_CHECKSUM_LO 0x1"},
      {"#ifndef SBN_0128_H\n", "#ifndef SBN_0128_X\n"},
      {"#define SBN_0128_IN_BUFFER 1\n", "\n"},
      {"#define SBN_0128_POINT(i) sbn_0128[i]\n", "\n"},
  };
  for (const auto& [from, to] : edits) {
    auto dir = baked();
    std::string h = read_text(dir / "sbn_0128.h");
    size_t at = h.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    h.replace(at, from.size(), to);
    if (to.find("CHECKSUM_LO 0x1") != std::string::npos) h.erase(at + to.size(), 1);  // keep 8 digits
    std::string old_sha = sha256_hex(read_text(dir / "sbn_0128.h"));
    write_text(dir / "sbn_0128.h", h);
    edit_manifest(dir, old_sha, sha256_hex(h));
    auto problems = verify_manifest((dir / "manifest.json").string());
    ASSERT_EQ(problems.size(), 1u) << to;
    EXPECT_EQ(problems[0].rfind("sbn_0128.h: ", 0), 0u) << problems[0];
  }
}

// verify reads only regular files, and none larger than a table can be.
TEST(Manifest, VerifyRefusesFifosDevicesAndHugeFiles) {
  auto dir = baked();
  std::filesystem::remove(dir / "sbn_0064.bin");
  ASSERT_EQ(::mkfifo((dir / "sbn_0064.bin").c_str(), 0644), 0);  // would block a plain read forever
  std::filesystem::remove(dir / "sbn_0128.h");
  std::filesystem::create_symlink("/dev/zero", dir / "sbn_0128.h");  // would grow until memory runs out
  std::filesystem::resize_file(dir / "sbn_tables.h", (size_t(64) << 20) + 1);  // sparse, 64 MiB + 1
  auto problems = verify_manifest((dir / "manifest.json").string());
  EXPECT_EQ(problems, (std::vector<std::string>{
                          "sbn_0064.bin: not a regular file", "sbn_0128.h: not a regular file",
                          "sbn_tables.h: larger than any table file (67108865 bytes, limit 67108864)"}));
}

}  // namespace
}  // namespace sbn::test
