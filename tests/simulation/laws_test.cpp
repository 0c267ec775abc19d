// The force-law registry (src/simulation/laws.h) is the one list: names round-trip, the
// error message and the README name every law, and each law has its own forces.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <set>
#include <stdexcept>
#include <string>

#include "sets/basic_sets.h"
#include "simulation/cpu_twin.h"
#include "simulation/params.h"

namespace sbn {
namespace {

TEST(Laws, NamesRoundTrip) {
  std::set<std::string> names;
  for (const LawInfo& l : kLaws) {
    EXPECT_EQ(law_name(l.law), l.name);
    EXPECT_EQ(parse_law(l.name), l.law);
    names.emplace(l.name);
  }
  EXPECT_EQ(names.size(), kLaws.size()) << "two laws share a name";
}

TEST(Laws, UnknownLawNamesEveryLaw) {
  try {
    parse_law("coulomb");
    FAIL() << "parse_law accepted 'coulomb'";
  } catch (const std::invalid_argument& e) {
    for (const LawInfo& l : kLaws) EXPECT_NE(std::string(e.what()).find(l.name), std::string::npos) << e.what();
  }
}

TEST(Laws, ReadmeListsEveryLaw) {
  std::ifstream in(SBN_SOURCE_DIR "/README.md");
  ASSERT_TRUE(in) << "cannot read README.md";
  std::string readme((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(readme.find("[--law " + law_choices() + "]"), std::string::npos)
      << "README.md's sbn-gen line should read [--law " << law_choices() << "]";
}

// A law the twin's switch forgets would not compile (-Werror=switch); one that maps to
// another law's case would give that law's forces. Every pair of laws differs here.
TEST(Laws, EachLawHasItsOwnForces) {
  const Points x = random_points(64, 5);
  std::vector<std::vector<glm::dvec3>> forces;
  for (const LawInfo& l : kLaws) {
    forces.push_back(cpu_accelerations(x, l.law, 1.0));
    for (const auto& a : forces.back()) ASSERT_TRUE(std::isfinite(glm::length(a))) << l.name;
  }
  for (size_t i = 0; i < forces.size(); ++i)
    for (size_t j = i + 1; j < forces.size(); ++j)
      EXPECT_NE(forces[i], forces[j]) << kLaws[i].name << " and " << kLaws[j].name << " give the same forces";
}

}  // namespace
}  // namespace sbn
