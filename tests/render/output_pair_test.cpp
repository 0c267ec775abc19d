// sbn-render's PREFIX.exr + PREFIX.png: checked before rendering, written both or neither.
// Failures are injected by making a target a directory, by fault points and by killing a
// child process at a fault point.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include "support/kill_at_fault.h"

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "render/output_pair.h"
#include "render/render_fixtures.h"
#include "util/fault_point.h"

namespace sbn::render::test {
namespace {

size_t files_in(const std::string& dir) {
  size_t n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) n += e.is_regular_file();
  return n;
}

TEST(OutputPair, WritesBothFiles) {
  Scratch dir;
  check_output_prefix(dir / "img");
  write_output_pair(dir / "img", "exr bytes", "png bytes");
  EXPECT_EQ(read_bytes(dir / "img.exr"), "exr bytes");
  EXPECT_EQ(read_bytes(dir / "img.png"), "png bytes");
  EXPECT_EQ(files_in(dir / ""), 2u);
}

TEST(OutputPair, SecondFileFailingLeavesNeither) {
  Scratch dir;
  std::filesystem::create_directory(dir / "img.png");  // the PNG cannot be renamed into place
  EXPECT_THROW(write_output_pair(dir / "img", "exr bytes", "png bytes"), std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(dir / "img.exr"));
  EXPECT_EQ(files_in(dir / ""), 0u);                                   // no staged file either
  EXPECT_THROW(check_output_prefix(dir / "img"), std::runtime_error);  // and the early check sees it
}

TEST(OutputPair, FirstFileFailingLeavesNeither) {
  Scratch dir;
  std::filesystem::create_directory(dir / "img.exr");
  EXPECT_THROW(write_output_pair(dir / "img", "exr bytes", "png bytes"), std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(dir / "img.png"));
  EXPECT_EQ(files_in(dir / ""), 0u);
}

TEST(OutputPair, AFailedPngRenameKeepsThePreviousPair) {
  Scratch dir;
  write_output_pair(dir / "img", "old exr", "old png");
  set_fault_hook([](const char* step, const char*) { return std::strcmp(step, "pair-rename-png") == 0 ? EIO : 0; });
  EXPECT_THROW(write_output_pair(dir / "img", "new exr", "new png"), std::runtime_error);
  set_fault_hook(nullptr);
  EXPECT_EQ(read_bytes(dir / "img.exr"), "old exr");
  EXPECT_EQ(read_bytes(dir / "img.png"), "old png");
  EXPECT_EQ(files_in(dir / ""), 2u);
}

TEST(OutputPair, ADirectoryInThePngsPlaceKeepsThePreviousExr) {
  Scratch dir;
  write_bytes(dir / "img.exr", "old exr");
  std::filesystem::create_directory(dir / "img.png");
  EXPECT_THROW(write_output_pair(dir / "img", "new exr", "new png"), std::runtime_error);
  EXPECT_EQ(read_bytes(dir / "img.exr"), "old exr");  // was removed
}

TEST(OutputPair, FifosAndSymlinksAreNotReplaced) {
  Scratch dir;
  ASSERT_EQ(::mkfifo((dir / "a.exr").c_str(), 0600), 0);
  EXPECT_THROW(check_output_prefix(dir / "a"), std::runtime_error);
  EXPECT_THROW(write_output_pair(dir / "a", "e", "p"), std::runtime_error);
  write_bytes(dir / "target", "keep");
  std::filesystem::create_symlink(dir / "target", dir / "b.png");
  EXPECT_THROW(check_output_prefix(dir / "b"), std::runtime_error);
  EXPECT_THROW(write_output_pair(dir / "b", "e", "p"), std::runtime_error);
  EXPECT_TRUE(std::filesystem::is_symlink(dir / "b.png"));
  EXPECT_FALSE(std::filesystem::exists(dir / "b.exr"));
}

// A child writes a new pair and is killed at `step`; the next check finishes or undoes it.
void kill_at(const std::string& prefix, const char* step) {
  const int status = sbn::test::run_killed_at(step, [&] { write_output_pair(prefix, "new exr", "new png"); });
  ASSERT_TRUE(status >= 0 && WIFSIGNALED(status)) << step;
}

TEST(OutputPair, AKillBetweenTheRenamesIsRolledForwardByTheNextRun) {
  Scratch dir;
  write_output_pair(dir / "img", "old exr", "old png");
  kill_at(dir / "img", "pair-rename-png");
  EXPECT_EQ(read_bytes(dir / "img.exr"), "new exr");  // the mismatched moment
  EXPECT_EQ(read_bytes(dir / "img.png"), "old png");
  check_output_prefix(dir / "img");
  EXPECT_EQ(read_bytes(dir / "img.exr"), "new exr");
  EXPECT_EQ(read_bytes(dir / "img.png"), "new png");
  EXPECT_EQ(files_in(dir / ""), 2u);
}

TEST(OutputPair, AKillBeforeTheCommitIsUndoneByTheNextRun) {
  Scratch dir;
  write_output_pair(dir / "img", "old exr", "old png");
  kill_at(dir / "img", "pair-commit");
  EXPECT_GT(files_in(dir / ""), 2u);  // staged files left
  check_output_prefix(dir / "img");
  EXPECT_EQ(read_bytes(dir / "img.exr"), "old exr");
  EXPECT_EQ(read_bytes(dir / "img.png"), "old png");
  EXPECT_EQ(files_in(dir / ""), 2u);
}

TEST(OutputPair, StagedFilesOfADeadRunAreRemoved) {
  Scratch dir;
  // What a run killed while staging leaves (pid 999999999 is above any pid_max).
  write_bytes(dir / "img.exr.staged.999999999", "half");
  check_output_prefix(dir / "img");
  EXPECT_EQ(files_in(dir / ""), 0u);
}

TEST(OutputPair, PrefixesThatNameNoFileOrNoDirectoryAreRejected) {
  Scratch dir;
  EXPECT_THROW(check_output_prefix(""), std::invalid_argument);
  EXPECT_THROW(check_output_prefix(dir / ""), std::invalid_argument);  // trailing slash
  EXPECT_THROW(check_output_prefix(dir / "."), std::invalid_argument);
  EXPECT_THROW(check_output_prefix(dir / "no/such/img"), std::runtime_error);
  EXPECT_EQ(files_in(dir / ""), 0u);  // the checks leave nothing behind
}

}  // namespace
}  // namespace sbn::render::test
