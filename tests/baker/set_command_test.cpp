// The set's regenerating command after a bake of some or all of its tables.
#include "set_command.h"

#include <gtest/gtest.h>

namespace sbn {
namespace {

const std::string kWhole = "sbn-bake --sizes 32..16384 --out tables";
const std::string kWithProgressive = kWhole + " && sbn-bake --sizes 4096 --out tables --progressive";

TEST(SetCommand, ABakeOfTheWholeSetWritesItsOwn) {
  EXPECT_EQ(set_command_after(kWhole, {"32..64", "tables", " --seed 2"}, true),
            "sbn-bake --sizes 32..64 --out tables --seed 2");
  EXPECT_EQ(set_command_after("", {"512", "tables", ""}, false), "sbn-bake --sizes 512 --out tables");
}

TEST(SetCommand, APartialBakeThatAPartCoversKeepsTheCommand) {
  EXPECT_EQ(set_command_after(kWhole, {"512", "tables", ""}, false), kWhole);
  EXPECT_EQ(set_command_after(kWhole, {"512,1024", "tables", ""}, false), kWhole);
  EXPECT_EQ(set_command_after(kWithProgressive, {"4096", "tables", " --progressive"}, false), kWithProgressive);
  EXPECT_EQ(set_command_after(kWithProgressive, {"2048", "tables", ""}, false), kWithProgressive);
}

TEST(SetCommand, ACopyOfTheSetIsRebuiltWhereItIs) {
  EXPECT_EQ(set_command_after(kWithProgressive, {"32..16384", "/tmp/copy", ""}, false),
            "sbn-bake --sizes 32..16384 --out /tmp/copy && sbn-bake --sizes 4096 --out /tmp/copy --progressive");
  // A quoted --out, with a quote inside, is one word in both commands.
  EXPECT_EQ(set_command_after("sbn-bake --sizes 32..64 --out 'a b'\\''c' --hops 2", {"32", "x", " --hops 2"}, false),
            "sbn-bake --sizes 32..64 --out x --hops 2");
}

TEST(SetCommand, AnythingElseIsAppended) {
  // Other flags, another kind, a size outside the spec: the old command alone would not
  // rebuild the table this bake wrote.
  for (const BakeCommand& run : {BakeCommand{"512", "tables", " --hops 2"},
                                 BakeCommand{"4096", "tables", " --progressive"}, BakeCommand{"65536", "tables", ""}})
    EXPECT_EQ(set_command_after(kWhole, run, false), kWhole + " && " + to_string(run)) << to_string(run);
  // A command of another shape is kept as it is and appended to.
  EXPECT_EQ(set_command_after("make tables", {"512", "tables", ""}, false),
            "make tables && sbn-bake --sizes 512 --out tables");
}

}  // namespace
}  // namespace sbn
