// sbn-render's PREFIX.exr + PREFIX.png: checked before rendering, written both or neither.
// The failure of the second file is injected by making its target a directory.
#include <gtest/gtest.h>

#include <filesystem>

#include "render/output_pair.h"
#include "render/render_fixtures.h"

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
