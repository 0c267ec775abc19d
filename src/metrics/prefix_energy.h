#pragma once
// Eq. 4 of every prefix of an ordered set at once: the quality of a progressive table,
// whose first k points are meant to be a good k-point set for every k.
#include <vector>

#include "sets/point_set.h"

namespace sbn {

// energies[k - 1] = E_k of points[0 .. k-1], for k = 1 .. N, in double, in O(N^2) (one pass
// over the pairs). Points are renormalised in double first, as energy() does; each E_k
// agrees with energy() on the prefix to rounding (tests/metrics).
std::vector<double> prefix_energies(const Points& points);

}  // namespace sbn
