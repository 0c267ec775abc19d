#include "sets/named_sets.h"

#include <stdexcept>

#include "sets/basic_sets.h"
#include "sets/healpix.h"
#include "sets/low_discrepancy.h"

namespace sbn {

const std::vector<NamedSet>& named_sets() {
#define SBN_NAMED_SET(name, rendered, label, ...) NamedSet{#name, rendered != 0, label, __VA_ARGS__},
  static const std::vector<NamedSet> sets = {
#include "sets/named_sets.def"
  };
#undef SBN_NAMED_SET
  return sets;
}

std::vector<std::string> named_set_methods() {
  std::vector<std::string> names;
  for (const NamedSet& s : named_sets()) names.emplace_back(s.name);
  return names;
}

std::vector<std::string> rendered_set_methods() {
  std::vector<std::string> names;
  for (const NamedSet& s : named_sets())
    if (s.rendered) names.emplace_back(s.name);
  return names;
}

std::string joined(const std::vector<std::string>& names, const std::string& separator) {
  std::string out;
  for (const auto& m : names) out += (out.empty() ? "" : separator) + m;
  return out;
}

Points generate_named_set(const std::string& method, uint32_t n, uint64_t seed) {
  if (n == 0) throw std::invalid_argument("point set '" + method + "' needs N >= 1");
  for (const NamedSet& s : named_sets())
    if (method == s.name) return s.generate(n, seed);
  throw std::invalid_argument("unknown point set '" + method + "' (known: " + joined(named_set_methods()) + ")");
}

}  // namespace sbn
