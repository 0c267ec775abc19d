#pragma once
// The structure measure of metrics/structure.h for the sizes above 4096, where its brute-force
// parts cost too much (the neighbour pairs and antipodes O(N^2), the spectrum O(N^2 l): hours
// at N = 65536). Neighbour memory and antipodal fraction from a bucket grid, the same numbers
// as the brute-force ones; the spectral roughness is not computed. These sizes start from a
// smaller table refined (refined_start.h), which they keep close to by design, so what is
// judged is the stored order: a seeded shuffle carries nothing of the start.
#include <cstdint>

#include "metrics/structure.h"
#include "sets/point_set.h"

namespace sbn {

// Equal to neighbour_memory(now, start, k) (same pairs, same ties by index).
double neighbour_memory_local(const Points& now, const Points& start, uint32_t k = 6);

// Equal to antipodal_fraction(points).
double antipodal_fraction_local(const Points& points);

// Does the stored order say where points lie? For two splits of the indices, the first half
// against the second and the even against the odd, the share of points whose nearest
// neighbour is in the other part, over what a random order gives ((N - N_own) / (N - 1));
// z: the larger |deviation| of the two in standard deviations of that binomial count. An
// order that follows position (a lattice's, a refinement's, a sort by z) has |z| of order
// sqrt(N); a random order, about 1.
struct OrderMixing {
  double halves = 0, parity = 0;  // observed over expected: 1 for a random order
  double z = 0;
};
OrderMixing order_mixing(const Points& points);

inline constexpr double kMaxOrderZ = 6;  // a random order exceeds it with probability ~1e-9

// As measure_structure with the roughness not measured (roughness -1, not judged): the neighbour
// memory against `start` is reported, and the order judged: `order`, order_mixing(points), has z
// at most kMaxOrderZ (computed once by the caller, which also records it).
StructureReport measure_structure_large(const Points& points, const Points& start, const OrderMixing& order);

}  // namespace sbn
