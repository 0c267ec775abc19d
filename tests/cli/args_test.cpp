// The shared option parser: integers and integer lists, with errors that name the option.
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "cli/args.h"

namespace sbn::test {
namespace {

// Args over a command line given as words (argv[0] is the tool).
Args parse(std::vector<std::string> words) {
  words.insert(words.begin(), "tool");
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  return Args(int(argv.size()), argv.data(), {"sizes", "n"}, {"help"});
}

std::string usage_error(const std::function<void()>& f) {
  try {
    f();
  } catch (const UsageError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Args, IntegerListParsesCommaItemsInRange) {
  EXPECT_EQ(parse({"--sizes", "32,64,,4096"}).integer_list("sizes", "1", 2, 4096),
            (std::vector<uint32_t>{32, 64, 4096}));
  EXPECT_EQ(parse({"--sizes=7"}).integer_list("sizes", "1", 2, 4096), (std::vector<uint32_t>{7}));
  EXPECT_EQ(parse({}).integer_list("sizes", "256,1024", 2, 4096), (std::vector<uint32_t>{256, 1024}));
}

TEST(Args, IntegerListNamesTheOptionAndTheBadItem) {
  EXPECT_EQ(usage_error([] {
              parse({"--sizes", "32,6x4"}).integer_list("sizes", "", 2, 4096);
            }),
            "--sizes: '6x4' is not a non-negative integer");
  EXPECT_EQ(usage_error([] {
              parse({"--sizes", "32,-1"}).integer_list("sizes", "", 2, 4096);
            }),
            "--sizes: '-1' is not a non-negative integer");
  EXPECT_EQ(usage_error([] {
              parse({"--sizes", "1"}).integer_list("sizes", "", 2, 4096);
            }),
            "--sizes: 1 is out of range [2, 4096]");
  EXPECT_EQ(usage_error([] {
              parse({"--sizes", "99999999999999999999"}).integer_list("sizes", "", 2, 4096);
            }),
            "--sizes: 99999999999999999999 is out of range [2, 4096]");
  EXPECT_EQ(usage_error([] { parse({"--sizes", ","}).integer_list("sizes", "", 2, 4096); }), "--sizes is empty");
  EXPECT_EQ(usage_error([] { parse({}).integer_list("sizes", "", 2, 4096); }), "--sizes is empty");
}

TEST(Args, IntegerAndParseIntegerShareTheRules) {
  EXPECT_EQ(parse({"--n", "12"}).integer("n", 3, 0, 100), 12u);
  EXPECT_EQ(parse({}).integer("n", 3, 0, 100), 3u);
  EXPECT_EQ(usage_error([] {
              parse({"--n", "12.5"}).integer("n", 3, 0, 100);
            }),
            "--n: '12.5' is not a non-negative integer");
  EXPECT_EQ(parse_integer("extra", "8192", 1, 1u << 20), 8192u);
  EXPECT_EQ(usage_error([] { parse_integer("extra", "0", 1, 10); }), "--extra: 0 is out of range [1, 10]");
}

TEST(Args, SplitListDropsEmptyItems) {
  EXPECT_EQ(split_list("a,b,,c,"), (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_TRUE(split_list("").empty());
}

}  // namespace
}  // namespace sbn::test
