// A table-set write is one transaction: a kill at every step, a failed system call (EIO,
// ENOSPC) at every step, a real full disk (a small tmpfs, when this runs as root) and a file
// size limit (RLIMIT_FSIZE) each leave the previous set byte for byte, or, once the switch
// has happened, the whole new set; the next write then completes.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "table_fixtures.h"
#include "tables/manifest.h"
#include "util/directory_lock.h"
#include "util/directory_swap.h"
#include "util/fault_point.h"

namespace sbn::test {
namespace {

namespace fs = std::filesystem;
using Files = std::map<std::string, std::string>;

const TableSetOptions kOptions = {"sbn-bake --out t", "sbn-bake test", "spherical blue noise"};

// The previous set: 32 and 64. The next one changes 32, keeps 64 and adds 48, so the write
// has new files, unchanged files (hard-linked) and carried files (a user's README).
std::vector<TableSetEntry> old_set() { return {{fibonacci_table(32)}, {fibonacci_table(64)}}; }
std::vector<TableSetEntry> new_set() {
  TableSetEntry changed{fibonacci_table(32)};
  changed.table.qs = 7.5;
  return {changed, {fibonacci_table(48)}, {fibonacci_table(64)}};
}

// Every entry of dir (hidden ones too) with its bytes.
// (The lock file is left out: each locker writes its pid into it.)
Files snapshot(const fs::path& dir) {
  Files out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename() != kLockFileName) out[e.path().filename().string()] = read_text(e.path());
  return out;
}

// What dir must hold after a complete write of `tables` over a directory holding `before`.
Files expected_after(const std::vector<TableSetEntry>& tables, Files before) {
  for (const auto& [name, bytes] : format_table_set(tables, kOptions)) before[name] = bytes;
  return before;
}

// The fault point schedule: count the points, act at number `target`.
struct Plan {
  enum Action { Record, Kill, Fail } action = Record;
  int target = -1, err = 0, seen = 0;
  std::vector<std::string> steps;
} g_plan;

int hook(const char* step, const char* file) {
  int index = g_plan.seen++;
  if (g_plan.action == Plan::Record)
    g_plan.steps.push_back(std::string(step) + " " + fs::path(file).filename().string());
  if (index != g_plan.target) return 0;
  if (g_plan.action == Plan::Kill) ::kill(::getpid(), SIGKILL);
  return g_plan.action == Plan::Fail ? g_plan.err : 0;
}

// Runs write_table_set(dir, new_set()) in a child with the plan set; returns its wait status.
int write_in_child(const fs::path& dir, Plan plan, const std::function<void()>& before = {}) {
  pid_t pid = ::fork();
  if (pid == 0) {
    g_plan = plan;
    set_fault_hook(hook);
    if (before) before();
    int rc = 0;
    try {
      write_table_set(dir.string(), new_set(), kOptions);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "child: %s\n", e.what());
      rc = 3;
    }
    ::_exit(rc);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

// A fresh directory holding the previous set and a user's file.
Files prepare(const fs::path& dir) {
  fs::remove_all(dir);
  fs::remove_all(staging_directory(dir.string()));
  fs::create_directories(dir);
  write_text(dir / "README.md", "not a table; must survive every write\n");
  write_table_set(dir.string(), old_set(), kOptions);
  EXPECT_EQ(verify_manifest((dir / "manifest.json").string()), std::vector<std::string>{});
  return snapshot(dir);
}

// The next run (no faults) completes and leaves exactly the new set and nothing else.
bool next_run_completes(const fs::path& dir, const Files& before, const std::string& what) {
  try {
    write_table_set(dir.string(), new_set(), kOptions);
  } catch (const std::exception& e) {
    ADD_FAILURE() << what << ": the next run failed: " << e.what();
    return false;
  }
  bool ok = snapshot(dir) == expected_after(new_set(), before) &&
            verify_manifest((dir / "manifest.json").string()).empty() && !fs::exists(staging_directory(dir.string()));
  EXPECT_TRUE(ok) << what << ": the next run did not leave exactly the new set";
  return ok;
}

// One line per injected failure, for docs/robustness.md.
void report(const char* fault, size_t step, const std::string& name, bool old_kept, bool new_whole, bool verifies,
            bool next_ok) {
  std::printf("%-6s step %2zu %-30s -> %s, verify %s, next run %s\n", fault, step, name.c_str(),
              old_kept    ? "previous set byte-identical"
              : new_whole ? "new set whole"
                          : "MIXED SET",
              verifies ? "ok" : "FAILS", next_ok ? "completes" : "FAILS");
}

// The fault points one clean write of the new set passes, in order.
std::vector<std::string> record_steps(const fs::path& dir) {
  prepare(dir);
  g_plan = Plan{};
  set_fault_hook(hook);
  write_table_set(dir.string(), new_set(), kOptions);
  set_fault_hook(nullptr);
  return g_plan.steps;
}

class Transaction : public ::testing::Test {
 protected:
  // tmpfs when there is one: fsync there costs nothing, so ~100 writes stay fast.
  fs::path root_ = fs::exists("/dev/shm") ? fs::path("/dev/shm") : fs::temp_directory_path();
  fs::path dir_ = root_ / ("sbn-transaction-" + std::to_string(::getpid())) / "t";
  fs::path mnt_ = dir_.parent_path() / "mnt";
  bool mounted_ = false;
  void TearDown() override {
    set_fault_hook(nullptr);
    if (mounted_) ::umount(mnt_.c_str());
    if (!HasFailure()) fs::remove_all(dir_.parent_path());
  }
};

TEST_F(Transaction, EveryStepIsAFaultPoint) {
  std::vector<std::string> steps = record_steps(dir_);
  std::string all;
  for (const auto& s : steps) all += s + "\n";
  // New and changed files are created, written and fsync'ed; unchanged and foreign ones linked.
  for (const char* s :
       {"create sbn_0032.bin", "write sbn_0032.h", "fsync manifest.json", "create sbn_0048.bin", "link sbn_0064.bin",
        "link README.md", "link .sbn-tables.lock", "fsync-dir .t.sbn-stage", "exchange t", "remove-old .t.sbn-stage"})
    EXPECT_NE(all.find(std::string(s) + "\n"), std::string::npos) << s << " missing from\n" << all;
  EXPECT_EQ(all.find("create sbn_0064.bin"), std::string::npos) << "an unchanged file was rewritten";
  std::printf("fault points in one write: %zu\n", steps.size());
}

// A kill at each step: before the exchange the old set is untouched, after it the new set
// is whole; either way it verifies, and the next run completes.
TEST_F(Transaction, KillAtEveryStepLeavesOneWholeSet) {
  std::vector<std::string> steps = record_steps(dir_);
  size_t commit = 0;
  while (commit < steps.size() && steps[commit].rfind("exchange", 0) != 0) ++commit;
  ASSERT_LT(commit, steps.size());
  for (size_t k = 0; k < steps.size(); ++k) {
    Files before = prepare(dir_);
    Plan kill;
    kill.action = Plan::Kill;
    kill.target = int(k);
    int status = write_in_child(dir_, kill);
    const std::string what = "kill before step " + std::to_string(k) + " (" + steps[k] + ")";
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << what;
    Files now = snapshot(dir_);
    bool old_kept = now == before, new_whole = now == expected_after(new_set(), before);
    if (k <= commit)
      EXPECT_TRUE(old_kept) << what << ": the previous set changed";
    else
      EXPECT_TRUE(new_whole) << what << ": the new set is not whole";
    bool verifies = verify_manifest((dir_ / "manifest.json").string()).empty();
    EXPECT_TRUE(verifies) << what;
    report("kill", k, steps[k], old_kept, new_whole, verifies, next_run_completes(dir_, before, what));
  }
}

// A system call failing with EIO or ENOSPC at each step: the write throws (naming the cause)
// and the old set is untouched, except after the switch, where only the parent's fsync can
// fail: the error says the new set is in place.
TEST_F(Transaction, FailedSystemCallAtEveryStepKeepsThePreviousSet) {
  std::vector<std::string> steps = record_steps(dir_);
  for (int err : {EIO, ENOSPC}) {
    bool after_commit = false;
    for (size_t k = 0; k < steps.size(); ++k) {
      Files before = prepare(dir_);
      const std::string what =
          std::string(std::strerror(err)) + " at step " + std::to_string(k) + " (" + steps[k] + ")";
      g_plan = Plan{Plan::Fail, int(k), err};
      set_fault_hook(hook);
      std::string message;
      try {
        write_table_set(dir_.string(), new_set(), kOptions);
      } catch (const std::runtime_error& e) {
        message = e.what();
      }
      set_fault_hook(nullptr);
      bool remove_old = steps[k].rfind("remove-old", 0) == 0;
      if (!remove_old) {
        EXPECT_NE(message.find(std::strerror(err)), std::string::npos) << what << ": " << message;
      }
      if (steps[k].rfind("fsync-parent", 0) == 0) after_commit = true;
      Files now = snapshot(dir_);
      bool old_kept = now == before, new_whole = now == expected_after(new_set(), before);
      bool verifies = verify_manifest((dir_ / "manifest.json").string()).empty();
      EXPECT_TRUE(verifies) << what;
      if (after_commit) {
        EXPECT_TRUE(new_whole) << what;
        if (!remove_old) {
          EXPECT_NE(message.find("the new set is in place"), std::string::npos) << message;
        }
      } else {
        EXPECT_TRUE(old_kept) << what << ": the previous set changed";
        EXPECT_FALSE(fs::exists(staging_directory(dir_.string()))) << what << ": staging directory left";
      }
      report(err == EIO ? "EIO" : "ENOSPC", k, steps[k], old_kept, new_whole, verifies,
             next_run_completes(dir_, before, what));
    }
  }
}

// RLIMIT_FSIZE: the kernel refuses a write past the limit (EFBIG) in the middle of a file.
TEST_F(Transaction, FileSizeLimitKeepsThePreviousSet) {
  Files before = prepare(dir_);
  int status = write_in_child(dir_, Plan{}, [] {
    ::signal(SIGXFSZ, SIG_IGN);
    struct rlimit lim = {2000, 2000};  // manifest.json (~3 KB, written first) does not fit
    ::setrlimit(RLIMIT_FSIZE, &lim);
  });
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 3) << "the write did not fail";
  EXPECT_EQ(snapshot(dir_), before);
  EXPECT_FALSE(fs::exists(staging_directory(dir_.string())));
  next_run_completes(dir_, before, "after RLIMIT_FSIZE");
}

// A real full disk: a 256 KiB tmpfs holding the old set cannot take a big new one beside it.
TEST_F(Transaction, FullDiskKeepsThePreviousSet) {
  fs::create_directories(mnt_);
  if (::mount("tmpfs", mnt_.c_str(), "tmpfs", 0, "size=256k") != 0)
    GTEST_SKIP() << "cannot mount a small tmpfs here (" << std::strerror(errno) << "; needs root)";
  mounted_ = true;
  fs::path dir = mnt_ / "t";
  Files before = prepare(dir);
  TableSetEntry big{fibonacci_table(8192)};  // ~360 KB of header: more than the disk holds
  std::string message;
  try {
    write_table_set(dir.string(), {big, {fibonacci_table(64)}}, kOptions);
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("No space left on device"), std::string::npos) << message;
  EXPECT_EQ(snapshot(dir), before);
  EXPECT_EQ(verify_manifest((dir / "manifest.json").string()), std::vector<std::string>{});
  EXPECT_FALSE(fs::exists(staging_directory(dir.string())));
  next_run_completes(dir, before, "after ENOSPC");
}

TEST_F(Transaction, RefusesDirectoriesItCannotReplaceWhole) {
  prepare(dir_);
  fs::create_directories(dir_ / "sub");
  EXPECT_THROW(write_table_set(dir_.string(), new_set(), kOptions), std::runtime_error);
  EXPECT_THROW(check_directory_replaceable(dir_.string()), std::runtime_error);
  fs::remove(dir_ / "sub");
  ::mkfifo((dir_ / "sbn_0048.h").c_str(), 0644);  // a listed name that is not a regular file
  EXPECT_THROW(write_table_set(dir_.string(), new_set(), kOptions), std::runtime_error);
  fs::remove(dir_ / "sbn_0048.h");
  EXPECT_NO_THROW(check_directory_replaceable(dir_.string()));
}

TEST_F(Transaction, LockIsHeldAcrossGenerations) {
  prepare(dir_);
  DirectoryLock mine(dir_.string());
  write_table_set(dir_.string(), new_set(), kOptions);  // re-entrant, and swaps the directory
  pid_t pid = ::fork();
  if (pid == 0) {
    try {
      DirectoryLock other(dir_.string(), DirectoryLock::Wait::Fail);
    } catch (const DirectoryBusy& e) {
      ::_exit(e.holder_pid == ::getppid() ? 0 : 4);
    }
    ::_exit(5);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "exit " << WEXITSTATUS(status);
}

}  // namespace
}  // namespace sbn::test
