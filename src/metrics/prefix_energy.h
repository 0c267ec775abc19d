#pragma once
// Eq. 4 of every prefix of an ordered set at once: the quality of a progressive table,
// whose first k points are meant to be a good k-point set for every k.
#include <cstdint>
#include <vector>

#include "sets/point_set.h"

namespace sbn {

// energies[k - 1] = E_k of points[0 .. k-1], for k = 1 .. N, in double, in O(N^2) (one pass
// over the pairs). Points are renormalised in double first, as energy() does; each E_k
// agrees with energy() on the prefix to rounding (tests/metrics).
std::vector<double> prefix_energies(const Points& points);

// The prefixes k = from..N against the conjectured optimum: ratio[k - from] = E_k / (0.8936
// k^-3/4), the worst ratio and its k (the first on a tie), and the median (the upper middle
// one). energies as prefix_energies gives them; from in 1..N.
struct PrefixRatios {
  std::vector<double> ratio;
  double worst = 0, median = 0;
  uint32_t worst_k = 0;
};
PrefixRatios prefix_ratios(const std::vector<double>& energies, uint32_t from);

}  // namespace sbn
