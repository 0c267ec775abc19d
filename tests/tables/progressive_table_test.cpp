// Progressive tables: the flag in the .bin, the manifest and the header agree, verify
// catches a disagreement, and the run-time-count macros compile and work in C and GLSL.
#include <gtest/gtest.h>

#include "table_fixtures.h"
#include "tables/manifest.h"
#include "tables/table_bin.h"
#include "tables/table_header.h"
#include "tables/table_loader_c.h"

namespace sbn::test {
namespace {

const char* kCommand = "sbn-bake --sizes 64 --progressive --out tables";

Table progressive_table(uint32_t n) {
  Table t = fibonacci_table(n);
  t.progressive = true;
  return t;
}

// A set with a plain and a progressive table of the same size, and a buffer-sized progressive one.
ScratchDir write_mixed_set() {
  auto dir = scratch_dir();
  std::vector<TableSetEntry> set = {{fibonacci_table(64)}, {progressive_table(64)}, {progressive_table(2000)}};
  write_table_set(dir.string(), set, {kCommand, "sbn-bake test", "spherical blue noise"});
  return dir;
}

TEST(ProgressiveTable, FlagIsInTheBinTheManifestAndTheHeader) {
  auto dir = write_mixed_set();
  TableLoad plain = load_table((dir / "sbn_0064.bin").string()),
            prog = load_table((dir / "sbn_progressive_0064.bin").string());
  ASSERT_TRUE(plain.ok() && prog.ok()) << prog.message;
  EXPECT_EQ(plain.table.flags, 0u);
  EXPECT_EQ(prog.table.flags, kTableFlagProgressive);
  for (const char* name : {"sbn_0064.bin", "sbn_progressive_0064.bin"}) {  // the C API says the same
    sbn_table* c = nullptr;
    ASSERT_EQ(sbn_table_load((dir / name).c_str(), &c, nullptr, 0), SBN_TABLE_OK);
    EXPECT_EQ(sbn_table_flags(c), std::string(name) == "sbn_0064.bin" ? 0u : uint32_t(SBN_TABLE_FLAG_PROGRESSIVE));
    sbn_table_free(c);
  }
  Manifest m = read_manifest((dir / "manifest.json").string());
  ASSERT_EQ(m.tables.size(), 3u);
  for (const auto& e : m.tables) EXPECT_EQ(e.progressive, e.name.rfind("sbn_progressive_", 0) == 0) << e.name;
  EXPECT_TRUE(verify_manifest((dir / "manifest.json").string()).empty());
  // Plain tables keep their old bytes: no flag word set, no "progressive" key, no macro.
  EXPECT_EQ(encode_table_bin(fibonacci_table(64)).substr(20, 4), std::string(4, '\0'));
  std::string json = read_text(dir / "manifest.json");
  EXPECT_EQ(json.find("\"progressive\": false"), std::string::npos);
  EXPECT_EQ(read_text(dir / "sbn_0064.h").find("PROGRESSIVE"), std::string::npos);
  // The index keeps one table per N: progressive headers are included by name.
  EXPECT_EQ(read_text(dir / "sbn_tables.h").find("sbn_progressive_"), std::string::npos);
  EXPECT_NE(read_text(dir / "sbn_progressive_0064.h").find("#define SBN_PROGRESSIVE_0064_PROGRESSIVE 1\n"),
            std::string::npos);
}

TEST(ProgressiveTable, VerifyReportsAManifestThatDisagreesWithTheFiles) {
  auto dir = write_mixed_set();
  std::string json = read_text(dir / "manifest.json");
  size_t at = json.find("\"progressive\": true");
  ASSERT_NE(at, std::string::npos);
  json.replace(at, 19, "\"progressive\": false");
  write_text(dir / "manifest.json", json);
  std::vector<std::string> problems = verify_manifest((dir / "manifest.json").string());
  ASSERT_FALSE(problems.empty());
  bool bin = false, header = false;
  for (const auto& p : problems) {
    bin = bin || p.find(".bin: flagged progressive, manifest says it is not") != std::string::npos;
    header = header || p.find(".h: says PROGRESSIVE, manifest says it is not") != std::string::npos;
  }
  EXPECT_TRUE(bin && header) << problems[0];
  json.replace(at, 20, "\"progressive\": 1");
  write_text(dir / "manifest.json", json);
  EXPECT_THROW(read_manifest((dir / "manifest.json").string()), std::runtime_error);
}

// The C macros: point i of any count K, and weights 4 pi / K that sum to 4 pi.
TEST(ProgressiveTable, CMacrosTakeTheCountAtRunTime) {
  auto dir = write_mixed_set();
  write_text(
      dir / "main.c",
      "#include <stdio.h>\n#include <stdlib.h>\n#include \"sbn_progressive_2000.h\"\n"
      "int main(int argc, char** argv) {\n"
      "  int count = argc > 1 ? atoi(argv[1]) : 0, i;\n  double sum = 0, last = 0;\n"
      "  if (!SBN_PROGRESSIVE_2000_COUNT_OK(count)) return 4;\n"
      "  for (i = 0; i < count; ++i) { sum += SBN_PROGRESSIVE_2000_WEIGHT(count); last = SBN_PROGRESSIVE_2000_SAMPLE(i)[2]; }\n"
      "  printf(\"%.4f %.9g\\n\", sum, last);\n  return 0;\n}\n");
  std::string out, cmd = std::string(SBN_CC) + " -std=c99 -Wall -Wextra -Wpedantic -Werror -o " + (dir / "p").string() +
                         " " + (dir / "main.c").string();
  ASSERT_EQ(run_command(cmd, &out), 0) << out;
  ASSERT_EQ(run_command((dir / "p").string() + " 37", &out), 0) << out;
  Table t = progressive_table(2000);
  char expect[64];
  std::snprintf(expect, sizeof expect, "12.5664 %.9g\n", double(t.xyz[3 * 36 + 2]));
  EXPECT_EQ(out, expect);
  EXPECT_EQ(run_command((dir / "p").string() + " 2001", &out), 4);
  EXPECT_EQ(run_command((dir / "p").string() + " 0", &out), 4);
}

// The frame macros: block t of K points is points [t K, (t + 1) K), K a power of two, inside the table.
TEST(ProgressiveTable, CFrameMacrosCheckTheBlockAndIndexIt) {
  auto dir = write_mixed_set();
  write_text(dir / "frame.c",
             "#include <stdio.h>\n#include <stdlib.h>\n#include \"sbn_progressive_2000.h\"\n"
             "int main(int argc, char** argv) {\n"
             "  int frame = argc > 2 ? atoi(argv[1]) : -1, count = argc > 2 ? atoi(argv[2]) : 0;\n"
             "  if (!SBN_PROGRESSIVE_2000_BLOCK_OK(frame, count)) return 4;\n"
             "  printf(\"%.9g\\n\", SBN_PROGRESSIVE_2000_BLOCK_SAMPLE(frame, count, 1)[0]);\n  return 0;\n}\n");
  std::string out, cmd = std::string(SBN_CC) + " -std=c99 -Wall -Wextra -Wpedantic -Werror -o " + (dir / "f").string() +
                         " " + (dir / "frame.c").string();
  ASSERT_EQ(run_command(cmd, &out), 0) << out;
  Table t = progressive_table(2000);
  ASSERT_EQ(run_command((dir / "f").string() + " 3 16", &out), 0) << out;
  char expect[64];
  std::snprintf(expect, sizeof expect, "%.9g\n", double(t.xyz[3 * (3 * 16 + 1)]));
  EXPECT_EQ(out, expect);
  EXPECT_EQ(run_command((dir / "f").string() + " 124 16", &out), 0);  // [1984, 2000): the last whole block
  EXPECT_EQ(run_command((dir / "f").string() + " 125 16", &out), 4);  // would end past 2000
  EXPECT_EQ(run_command((dir / "f").string() + " 0 24", &out), 4);    // not a power of two
  EXPECT_EQ(run_command((dir / "f").string() + " 0 0", &out), 4);
  EXPECT_EQ(run_command((dir / "f").string() + " 0 1024", &out), 0);
  EXPECT_EQ(run_command((dir / "f").string() + " 1 1024", &out), 4);
}

TEST(ProgressiveTable, GlslMacrosCompileOnBothPaths) {
  auto dir = write_mixed_set();
  for (const char* prelude : {"#define SBN_CONST_ARRAY_MAX_N 64\n", "#define SBN_CONST_ARRAY_MAX_N 0\n"}) {
    std::string src =
        std::string("#version 450\n#extension GL_GOOGLE_include_directive : require\n") + prelude +
        "#include \"sbn_progressive_2000.h\"\n#include \"sbn_progressive_0064.h\"\nlayout(local_size_x = 8) in;\n"
        "layout(std430, binding = 0) writeonly buffer Out { float o[]; };\n"
        "layout(std430, binding = 1) readonly buffer Count { uint count; };\n"
        "layout(std430, binding = 2) SBN_PROGRESSIVE_2000_BUFFER;\n" +
        (std::strstr(prelude, "MAX_N 0\n") ? "layout(std430, binding = 3) SBN_PROGRESSIVE_0064_BUFFER;\n" : "") +
        "void main() {\n  vec3 s = vec3(0.0);\n"
        "  for (uint i = 0u; i < count; ++i) s += SBN_PROGRESSIVE_2000_SAMPLE(i) * SBN_PROGRESSIVE_2000_WEIGHT(count);\n"
        "  if (SBN_PROGRESSIVE_0064_COUNT_OK(count)) s += SBN_PROGRESSIVE_0064_SAMPLE(0u);\n"
        "  if (SBN_PROGRESSIVE_2000_BLOCK_OK(count, 16u)) s += SBN_PROGRESSIVE_2000_BLOCK_SAMPLE(count, 16u, 3u);\n"
        "  if (SBN_PROGRESSIVE_0064_BLOCK_OK(1, 32)) s += SBN_PROGRESSIVE_0064_BLOCK_SAMPLE(1, 32, 0);\n"
        "  o[0] = s.x + float(SBN_PROGRESSIVE_2000_PROGRESSIVE);\n}\n";
    GlslCompile c = compile_glsl(dir.path(), src);
    EXPECT_EQ(c.exit_code, 0) << prelude << "\n" << c.log;
  }
}

}  // namespace
}  // namespace sbn::test
