#include "size_spec.h"

#include <gtest/gtest.h>

namespace sbn {
namespace {

using V = std::vector<uint32_t>;

TEST(SizeSpec, PowersOfTwoRange) {
  EXPECT_EQ(parse_size_spec("32..4096"), (V{32, 64, 128, 256, 512, 1024, 2048, 4096}));
  EXPECT_EQ(parse_size_spec("48..400"), (V{48, 96, 192, 384}));
}

TEST(SizeSpec, SteppedRangesListsAndSingles) {
  EXPECT_EQ(parse_size_spec("100..400:100"), (V{100, 200, 300, 400}));
  EXPECT_EQ(parse_size_spec("48,96,100..400:100"), (V{48, 96, 100, 200, 300, 400}));
  EXPECT_EQ(parse_size_spec("256,64,256"), (V{64, 256}));  // sorted, no repeats
  EXPECT_EQ(parse_size_spec("2"), (V{2}));
  EXPECT_EQ(parse_size_spec("65536"), (V{65536}));
}

void expect_error(const std::string& spec, const std::string& names) {
  try {
    parse_size_spec(spec);
    ADD_FAILURE() << "accepted '" << spec << "'";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(names), std::string::npos) << spec << ": " << e.what();
  }
}

TEST(SizeSpec, BadSpecsNameTheBadPart) {
  expect_error("abc", "'abc'");
  expect_error("0", "'0'");
  expect_error("1", "at least 2");
  expect_error("4096..32", "'4096..32'");
  expect_error("32..4096:0", "step '0'");
  expect_error("70000", "maximum 65536");
  expect_error("32..99999999999", "maximum");
  expect_error("64,,128", "empty item");
  expect_error("", "empty");
  expect_error("-5", "'-5'");
  expect_error("32..", "''");
  expect_error("64,x7", "'x7'");
}

}  // namespace
}  // namespace sbn
