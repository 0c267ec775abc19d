// Merging shards: one set out of sets written apart; refusals leave the target as it was;
// a kill at every step of the write leaves the old set or the whole merged one.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <map>

#include "committed_view.h"
#include "table_fixtures.h"
#include "tables/manifest.h"
#include "tables/table_merge.h"
#include "util/directory_lock.h"
#include "util/fault_point.h"

namespace sbn::test {
namespace {

namespace fs = std::filesystem;
using Files = std::map<std::string, std::string>;

const TableSetOptions kOptions = {"sbn-bake --sizes 32..64 --out t", "sbn-bake 0.1.0", "spherical blue noise"};

TableSetEntry baked(uint32_t n, const std::string& law = "inverse-square") {
  TableSetEntry e{fibonacci_table(n)};
  e.tuning = {{"settings", {{"law", law}, {"seed", 1}}}, {"seconds", 1.5}};
  e.command = "sbn-bake --sizes " + std::to_string(n) + " --out t";
  return e;
}

// A shard: dir/name holding the given tables.
fs::path shard(const ScratchDir& dir, const std::string& name, std::vector<TableSetEntry> tables,
               const TableSetOptions& options = kOptions) {
  fs::path p = dir / name;
  write_table_set(p.string(), tables, options);
  return p;
}

Files snapshot(const fs::path& dir) {
  Files out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename() != kLockFileName) out[e.path().filename().string()] = read_text(e.path());
  return out;
}

const MergeOptions kMerge = {false, "sbn-table merge a b --out out"};

TEST(Merge, JoinsShardsIntoOneVerifiedSet) {
  auto dir = scratch_dir();
  fs::path a = shard(dir, "a", {baked(32)}), b = shard(dir, "b", {baked(64), baked(48)});
  EXPECT_EQ(merge_table_sets({a.string(), b.string()}, (dir / "out").string(), kMerge), 3u);
  EXPECT_EQ(verify_manifest((dir / "out/manifest.json").string()), std::vector<std::string>{});
  Manifest m = read_manifest((dir / "out/manifest.json").string());
  ASSERT_EQ(m.tables.size(), 3u);
  EXPECT_EQ(m.command, kMerge.command);
  EXPECT_EQ(m.tool_version, kOptions.tool_version);
  for (const char* bin : {"sbn_0032.bin", "sbn_0048.bin", "sbn_0064.bin"})
    EXPECT_EQ(read_text(dir / "out" / bin), read_text((std::string(bin) == "sbn_0032.bin" ? a : b) / bin)) << bin;
  // Each table keeps its own record (command, tuning), as the shard had it.
  EXPECT_EQ(m.tables[0].command, "sbn-bake --sizes 32 --out t");
  EXPECT_EQ(m.tables[0].tuning.at("seconds"), 1.5);
  // The same bytes as a set written whole, apart from the set's command.
  TableSetOptions whole = kOptions;
  whole.command = kMerge.command;
  for (const auto& [name, bytes] : format_table_set({baked(32), baked(48), baked(64)}, whole))
    EXPECT_EQ(read_text(dir / "out" / name), bytes) << name;
  // A table in two shards with the same bytes and record is kept once.
  fs::path again = shard(dir, "again", {baked(32)});
  EXPECT_EQ(merge_table_sets({a.string(), again.string(), b.string()}, (dir / "out2").string(), kMerge), 3u);
}

// Each refusal: MergeRefused naming the cause, and the target exactly as it was.
void expect_refused(const ScratchDir& dir, const std::vector<fs::path>& shards, const std::string& cause,
                    bool allow = false) {
  fs::path out = dir / "out";
  if (!fs::exists(out)) write_table_set(out.string(), {baked(128)}, kOptions);  // the target's current set
  Files before = snapshot(out);
  std::vector<std::string> names;
  for (const fs::path& s : shards) names.push_back(s.string());
  try {
    merge_table_sets(names, out.string(), {allow, kMerge.command});
    ADD_FAILURE() << "merged, expected a refusal: " << cause;
  } catch (const MergeRefused& e) {
    EXPECT_NE(std::string(e.what()).find(cause), std::string::npos) << e.what();
  }
  EXPECT_EQ(snapshot(out), before) << cause;
}

TEST(Merge, RefusesAConflictingShard) {
  auto dir = scratch_dir();
  TableSetEntry other = baked(64);
  std::swap_ranges(other.table.xyz.begin(), other.table.xyz.begin() + 3, other.table.xyz.begin() + 3);  // points 0, 1
  fs::path a = shard(dir, "a", {baked(64)}), b = shard(dir, "b", {other});
  expect_refused(dir, {a, b}, "conflicting shards: sbn_0064 differs between");
  expect_refused(dir, {a, b}, "conflicting shards: sbn_0064 differs between", true);  // never allowed
}

TEST(Merge, RefusesOtherSettingsAndToolVersionsUnlessTold) {
  auto dir = scratch_dir();
  TableSetOptions newer = kOptions;
  newer.tool_version = "sbn-bake 0.2.0";
  fs::path a = shard(dir, "a", {baked(32)}), b = shard(dir, "b", {baked(64)}, newer),
           c = shard(dir, "c", {baked(48, "cosine")});
  expect_refused(dir, {a, b}, "baked by sbn-bake 0.2.0");
  expect_refused(dir, {a, c}, "sbn_0048 was baked with other settings");
  EXPECT_EQ(merge_table_sets({a.string(), b.string(), c.string()}, (dir / "told").string(), {true, kMerge.command}),
            3u);
  EXPECT_EQ(verify_manifest((dir / "told/manifest.json").string()), std::vector<std::string>{});
}

// Every checksum is checked before anything is written: a shard with a damaged derived file
// (its .bin intact) or a damaged .bin is refused.
TEST(Merge, VerifiesEveryShardFirst) {
  auto dir = scratch_dir();
  fs::path a = shard(dir, "a", {baked(32)}), b = shard(dir, "b", {baked(64)});
  std::string wgsl = read_text(b / "sbn_0064.wgsl");
  write_text(b / "sbn_0064.wgsl", wgsl + " ");
  expect_refused(dir, {a, b}, "does not verify: sbn_0064.wgsl: sha256 mismatch");
  write_text(b / "sbn_0064.wgsl", wgsl);
  std::string bin = read_text(a / "sbn_0032.bin");
  bin[80] ^= 1;
  write_text(a / "sbn_0032.bin", bin);
  expect_refused(dir, {a, b}, "does not verify: sbn_0032.bin: sha256 mismatch");
  expect_refused(dir, {dir / "nowhere", b}, "no manifest.json");
}

int g_kill_at = -1, g_seen = 0;
int kill_hook(const char*, const char*) {
  if (g_seen++ == g_kill_at) ::kill(::getpid(), SIGKILL);
  return 0;
}

// A kill at each step of the merge's write: the target holds its old set or the whole
// merged one, verifies either way, and a second merge completes.
TEST(Merge, AKillAtEveryStepLeavesTheOldSetOrTheMergedOne) {
  auto dir = scratch_dir();
  fs::path a = shard(dir, "a", {baked(32)}), b = shard(dir, "b", {baked(64)}), out = dir / "out";
  const std::vector<std::string> shards = {a.string(), b.string()};
  // The merged set, and the number of fault points its write over the old set passes.
  fs::path probe = dir / "probe";
  write_table_set(probe.string(), {baked(128)}, kOptions);
  g_seen = 0;
  g_kill_at = -1;
  set_fault_hook(kill_hook);
  merge_table_sets(shards, probe.string(), kMerge);
  set_fault_hook(nullptr);
  const int steps = g_seen;
  ASSERT_GT(steps, 5);
  const Files merged = snapshot(probe);
  int old_kept = 0, new_whole = 0;
  for (int k = 0; k < steps; ++k) {
    fs::remove_all(out);
    write_table_set(out.string(), {baked(128)}, kOptions);
    const Files before = snapshot(out);
    pid_t pid = ::fork();
    if (pid == 0) {
      g_seen = 0;
      g_kill_at = k;
      set_fault_hook(kill_hook);
      try {
        merge_table_sets(shards, out.string(), kMerge);
      } catch (...) {
        ::_exit(3);
      }
      ::_exit(0);
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "step " << k;
    // What a reader sees: the journal may hold the rest of a committed merge for the next write.
    const Files now = committed_view(out);
    const Files& merged_over_old = merged;  // the old set's files not in the new one are carried over
    old_kept += now == before;
    new_whole += now == merged_over_old;
    EXPECT_TRUE(now == before || now == merged_over_old) << "kill at step " << k << ": a mix of two sets";
    EXPECT_EQ(verify_manifest((out / "manifest.json").string()), std::vector<std::string>{}) << "step " << k;
    merge_table_sets(shards, out.string(), kMerge);  // the next merge completes
    EXPECT_EQ(snapshot(out), merged_over_old) << "step " << k;
  }
  EXPECT_GT(old_kept, 0);
  EXPECT_GT(new_whole, 0);
}

}  // namespace
}  // namespace sbn::test
