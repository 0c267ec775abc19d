// The tools' help texts list the force laws and the point sets from their registries
// (src/simulation/laws.h, src/sets/named_sets.def): a law or set added there shows up in
// every help text, and a list written by hand would fail here.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <string>

#include "sets/named_sets.h"
#include "simulation/params.h"

namespace sbn {
namespace {

std::string help_of(const std::string& tool) {
  std::string out;
  FILE* p = ::popen((tool + " --help 2>&1").c_str(), "r");
  if (!p) return out;
  std::array<char, 4096> buf;
  for (size_t got; (got = std::fread(buf.data(), 1, buf.size(), p)) > 0;) out.append(buf.data(), got);
  EXPECT_EQ(::pclose(p), 0) << tool << " --help";
  return out;
}

TEST(HelpLists, GenNamesEveryLawAndSet) {
  const std::string help = help_of(SBN_GEN_EXE);
  EXPECT_NE(help.find("--law L              " + law_help() + "\n"), std::string::npos) << help;
  EXPECT_NE(help.find(joined(named_set_methods()) + "\n"), std::string::npos) << help;
}

TEST(HelpLists, BakeNamesEveryLaw) {
  const std::string help = help_of(SBN_BAKE_EXE);
  EXPECT_NE(help.find("--law L              " + law_help() + "\n"), std::string::npos) << help;
}

#ifdef SBN_RENDER_EXE
TEST(HelpLists, RenderNamesEveryRenderedSet) {
  const std::string help = help_of(SBN_RENDER_EXE);
  EXPECT_NE(help.find("--set S              sbn (default), " + joined(rendered_set_methods()) + ", or\n"),
            std::string::npos)
      << help;
}
#endif

}  // namespace
}  // namespace sbn
