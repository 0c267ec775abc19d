#pragma once
// Every non-simulated point set by name, for sbn-gen --method, the renderer's peer tables
// and the comparisons. The list itself is src/sets/named_sets.def.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "sets/point_set.h"

namespace sbn {

struct NamedSet {
  std::string_view name;   // the --method / --set spelling
  bool rendered;           // sbn-render is built with tables of it
  std::string_view label;  // how reports name it
  Points (*generate)(uint32_t n, uint64_t seed);
};

// The rows of named_sets.def, in its order.
const std::vector<NamedSet>& named_sets();

// Throws std::invalid_argument for an unknown method (the message lists the known ones),
// N = 0, or an N the set cannot make (healpix: N = 12 Nside^2).
Points generate_named_set(const std::string& method, uint32_t n, uint64_t seed);

// The names generate_named_set accepts, in named_sets.def's order.
std::vector<std::string> named_set_methods();
// Those of the rendered sets, in the same order.
std::vector<std::string> rendered_set_methods();
// "a, b, c": for help texts and error messages.
std::string joined(const std::vector<std::string>& names, const std::string& separator = ", ");

}  // namespace sbn
