#pragma once
// Every non-simulated point set by name, for sbn-gen --method and the comparisons.
#include <cstdint>
#include <string>
#include <vector>

#include "sets/point_set.h"

namespace sbn {

// method: fibonacci, random (uses seed), hammersley, sobol, lp, healpix (N = 12 Nside^2).
// Throws std::invalid_argument for an unknown method, N = 0, or an N healpix cannot make.
Points generate_named_set(const std::string& method, uint32_t n, uint64_t seed);

// The names generate_named_set accepts, in a fixed order.
std::vector<std::string> named_set_methods();

}  // namespace sbn
