// A table-set write is one transaction: a kill at every step, a failed system call (EIO,
// ENOSPC) at every step, a real full disk (a small tmpfs, when this runs as root) and a file
// size limit (RLIMIT_FSIZE) each leave the previous set byte for byte, or, once the commit
// point has passed, the new set as readers see it (the journal names the staged files);
// the next write then completes. Files others write into the directory meanwhile, and
// anything else in it, are never deleted or put back.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "committed_view.h"
#include "table_fixtures.h"
#include "tables/manifest.h"
#include "util/directory_lock.h"
#include "util/fault_point.h"
#include "util/file_set_commit.h"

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

// Every entry of dir (hidden ones too) with its bytes, the commit's own files included.
// (The lock file is left out: each locker writes its pid into it.)
Files snapshot(const fs::path& dir) {
  Files out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename() != kLockFileName && e.is_regular_file())
      out[e.path().filename().string()] = read_text(e.path());
  return out;
}

bool leftovers(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir))
    if (commit_file(e.path().filename().string())) return true;
  return false;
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
            verify_manifest((dir / "manifest.json").string()).empty() && !leftovers(dir);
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
  // Changed and new files are staged, written and fsync'ed; unchanged ones are not touched.
  for (const char* s : {"journal .sbn-commit", "create .sbn_0032.bin.sbn-new", "write .sbn_0032.h.sbn-new",
                        "fsync .manifest.json.sbn-new", "create .sbn_0048.bin.sbn-new", "commit .sbn-commit",
                        "rename sbn_0032.bin", "rename manifest.json", "remove-journal .sbn-commit"})
    EXPECT_NE(all.find(std::string(s) + "\n"), std::string::npos) << s << " missing from\n" << all;
  EXPECT_EQ(all.find("sbn_0064.bin"), std::string::npos) << "an unchanged file was rewritten";
  EXPECT_EQ(all.find("README"), std::string::npos) << "a user's file was touched";
  size_t last_rename = all.rfind("rename ");
  EXPECT_EQ(all.compare(last_rename, 21, "rename manifest.json\n"), 0) << "the manifest is not renamed last";
  std::printf("fault points in one write: %zu\n", steps.size());
}

size_t commit_step(const std::vector<std::string>& steps) {
  size_t commit = 0;
  while (commit < steps.size() && steps[commit].rfind("commit ", 0) != 0) ++commit;
  return commit;
}

// A kill at each step: up to the commit point the old set is untouched, after it readers
// see the whole new set; either way it verifies, and the next run completes.
TEST_F(Transaction, KillAtEveryStepLeavesOneWholeSet) {
  std::vector<std::string> steps = record_steps(dir_);
  const size_t commit = commit_step(steps);
  ASSERT_LT(commit, steps.size());
  for (size_t k = 0; k < steps.size(); ++k) {
    Files before = prepare(dir_);
    Plan kill;
    kill.action = Plan::Kill;
    kill.target = int(k);
    int status = write_in_child(dir_, kill);
    const std::string what = "kill before step " + std::to_string(k) + " (" + steps[k] + ")";
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << what;
    Files now = committed_view(dir_);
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

// A system call failing with EIO or ENOSPC at each step: the write throws (naming the
// cause); up to the commit point the old set is untouched and nothing of the write is left,
// after it the error says the new set is in place.
TEST_F(Transaction, FailedSystemCallAtEveryStepKeepsThePreviousSet) {
  std::vector<std::string> steps = record_steps(dir_);
  const size_t commit = commit_step(steps);
  for (int err : {EIO, ENOSPC}) {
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
      EXPECT_NE(message.find(std::strerror(err)), std::string::npos) << what << ": " << message;
      Files now = committed_view(dir_);
      bool old_kept = now == before, new_whole = now == expected_after(new_set(), before);
      bool verifies = verify_manifest((dir_ / "manifest.json").string()).empty();
      EXPECT_TRUE(verifies) << what;
      if (k > commit) {
        EXPECT_TRUE(new_whole) << what;
        EXPECT_NE(message.find("the new set is in place"), std::string::npos) << message;
      } else {
        EXPECT_TRUE(old_kept) << what << ": the previous set changed";
        EXPECT_EQ(snapshot(dir_), before) << what << ": files of the write left";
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
    struct rlimit lim = {2000, 2000};  // manifest.json (~3 KB) does not fit
    ::setrlimit(RLIMIT_FSIZE, &lim);
  });
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 3) << "the write did not fail";
  EXPECT_EQ(snapshot(dir_), before);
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
  next_run_completes(dir, before, "after ENOSPC");
}

TEST_F(Transaction, SubdirectoriesStayAndNonRegularTargetsAreRefused) {
  prepare(dir_);
  fs::create_directories(dir_ / "sub");
  write_text(dir_ / "sub" / "x", "kept");
  EXPECT_NO_THROW(check_directory_replaceable(dir_.string()));
  EXPECT_NO_THROW(write_table_set(dir_.string(), new_set(), kOptions));  // used to refuse: the swap could not carry it
  EXPECT_EQ(read_text(dir_ / "sub" / "x"), "kept");
  ::mkfifo((dir_ / "sbn_0096.h").c_str(), 0644);  // a listed name that is not a regular file
  EXPECT_THROW(write_table_set(dir_.string(), {{fibonacci_table(96)}}, kOptions), std::runtime_error);
  EXPECT_FALSE(leftovers(dir_));
}

TEST_F(Transaction, LockIsHeldAcrossWrites) {
  prepare(dir_);
  DirectoryLock mine(dir_.string());
  write_table_set(dir_.string(), new_set(), kOptions);  // re-entrant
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

// Another program writes into the directory while sets are written: a file every few
// hundred microseconds, and rename-saves of one file. None may be lost or put back.
TEST_F(Transaction, FilesOthersWriteDuringWritesSurvive) {
  prepare(dir_);
  std::atomic<bool> stop{false};
  std::atomic<int> created{0}, saved{0};
  std::thread other([&] {
    while (!stop) {
      int i = created++;
      write_text(dir_ / ("user-" + std::to_string(i)), std::to_string(i));
      write_text(dir_ / ".notes.tmp", std::to_string(i));
      fs::rename(dir_ / ".notes.tmp", dir_ / "notes.txt");  // an editor's save
      saved = i;
      std::this_thread::sleep_for(std::chrono::microseconds(300));
    }
  });
  int writes = 0;
  for (; writes < 2000 && (writes < 100 || created < 1000); ++writes)
    write_table_set(dir_.string(), writes % 2 ? old_set() : new_set(), kOptions);
  stop = true;
  other.join();
  int lost = 0;
  for (int i = 0; i < created; ++i) lost += !fs::exists(dir_ / ("user-" + std::to_string(i)));
  EXPECT_EQ(lost, 0) << "of " << created << " files";
  EXPECT_EQ(read_text(dir_ / "notes.txt"), std::to_string(saved.load())) << "a save was put back";
  EXPECT_TRUE(verify_manifest((dir_ / "manifest.json").string()).empty());
  std::printf("files created during %d writes: %d, lost %d\n", writes, created.load(), lost);
}

// verify_manifest running beside writes never reports a mix of two sets.
TEST_F(Transaction, VerifyDuringWritesSeesOneSet) {
  prepare(dir_);
  std::atomic<bool> stop{false};
  std::atomic<int> runs{0}, failures{0};
  std::string first_failure;
  std::thread reader([&] {
    while (!stop) {
      std::vector<std::string> problems = verify_manifest((dir_ / "manifest.json").string());
      ++runs;
      if (!problems.empty() && failures++ == 0) first_failure = problems[0];
    }
  });
  for (int k = 0; k < 150; ++k) write_table_set(dir_.string(), k % 2 ? old_set() : new_set(), kOptions);
  stop = true;
  reader.join();
  EXPECT_EQ(failures, 0) << "of " << runs << " verifications; first: " << first_failure;
  std::printf("verifications during 150 writes: %d, failed %d\n", runs.load(), failures.load());
}

// "--out sl/../tables" with sl a symlink: the kernel's "sl/.." is the parent of sl's
// target, and the lock, the reads and the writes all use that one directory.
TEST_F(Transaction, APathThroughASymlinkIsOneDirectory) {
  const fs::path base = dir_.parent_path() / "sym";
  fs::create_directories(base / "deep" / "inner");
  fs::create_directories(base / "tables");  // the lexical reading of sl/../tables
  fs::create_symlink(base / "deep" / "inner", base / "sl");
  const std::string out = (base / "sl" / ".." / "tables").string();
  write_table_set(out, old_set(), kOptions);
  write_table_set(out, new_set(), kOptions);
  const fs::path real = base / "deep" / "tables";
  EXPECT_TRUE(fs::is_empty(base / "tables")) << "wrote into the lexical directory";
  EXPECT_EQ(committed_view(real), expected_after(new_set(), {}));
  EXPECT_TRUE(verify_manifest((real / "manifest.json").string()).empty());
}

// The old scheme staged beside DIR as ".DIR.sbn-stage" and removed what was there.
TEST_F(Transaction, AUserDirectoryNamedLikeTheOldStageIsLeftAlone) {
  prepare(dir_);
  const fs::path theirs = dir_.parent_path() / ("." + dir_.filename().string() + ".sbn-stage");
  fs::create_directories(theirs);
  write_text(theirs / "mine.txt", "a user's file");
  write_table_set(dir_.string(), new_set(), kOptions);
  check_directory_replaceable(dir_.string());
  EXPECT_EQ(read_text(theirs / "mine.txt"), "a user's file");
}

TEST_F(Transaction, AFailedProbeLeavesNothing) {
  prepare(dir_);
  Files before = snapshot(dir_);
  for (const char* step : {"probe-create", "probe-rename"}) {
    static const char* target;
    target = step;
    set_fault_hook([](const char* s, const char*) { return std::strcmp(s, target) == 0 ? EROFS : 0; });
    EXPECT_THROW(check_directory_replaceable(dir_.string()), std::runtime_error) << step;
    set_fault_hook(nullptr);
    EXPECT_EQ(snapshot(dir_), before) << step;
  }
}

// Where a directory swap cannot work (it renamed DIR itself, in DIR's parent): a mount
// point (a bind mount of DIR onto itself) and an overlayfs lower layer. Needs root.
TEST_F(Transaction, WorksOnABindMountAndAnOverlayLowerLayer) {
  Files before = prepare(dir_);
  if (::mount(dir_.c_str(), dir_.c_str(), nullptr, MS_BIND, nullptr) != 0)
    GTEST_SKIP() << "cannot bind-mount here (" << std::strerror(errno) << "; needs root)";
  EXPECT_NO_THROW(check_directory_replaceable(dir_.string()));
  EXPECT_NO_THROW(write_table_set(dir_.string(), new_set(), kOptions));
  EXPECT_EQ(committed_view(dir_), expected_after(new_set(), before));
  ::umount(dir_.c_str());
  const fs::path o = dir_.parent_path() / "overlay";
  fs::create_directories(o / "lower" / "t");
  fs::create_directories(o / "upper");
  fs::create_directories(o / "work");
  fs::create_directories(o / "merged");
  for (const auto& e : fs::directory_iterator(dir_)) fs::copy_file(e.path(), o / "lower" / "t" / e.path().filename());
  const std::string opts = "lowerdir=" + (o / "lower").string() + ",upperdir=" + (o / "upper").string() +
                           ",workdir=" + (o / "work").string();
  if (::mount("overlay", (o / "merged").c_str(), "overlay", 0, opts.c_str()) != 0) {
    fs::remove_all(o);
    GTEST_SKIP() << "cannot mount an overlay here (" << std::strerror(errno) << ")";
  }
  std::string message;
  try {
    write_table_set((o / "merged" / "t").string(), old_set(), kOptions);
  } catch (const std::exception& e) {
    message = e.what();
  }
  EXPECT_EQ(message, "");
  EXPECT_TRUE(verify_manifest((o / "merged" / "t" / "manifest.json").string()).empty());
  ::umount((o / "merged").c_str());
  fs::remove_all(o);
}

}  // namespace
}  // namespace sbn::test
