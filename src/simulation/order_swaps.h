#pragma once
// Improves the order of a progressive table's points with their positions kept: swaps of two
// points of the range [first, last) that lower the weighted objective (progressive_descent.h).
// A swap inside one level leaves the prefixes that end at the level's bounds (the powers of two
// and the full set) with the same points, so they do not move; what changes are the prefixes
// in between and the blocks. docs/progressive.md.
#include <cstdint>

#include "simulation/progressive_descent.h"

namespace sbn {

struct SwapSearch {
  uint32_t tried = 0, taken = 0;
  double objective_before = 0, objective_after = 0;  // as progressive_objective
};

// `trials` random pairs (seeded) of positions in [first, last); each swap is kept if it lowers
// the objective. O(N) per trial. Throws std::invalid_argument for a range outside the points.
SwapSearch improve_order_by_swaps(Points& points, const SubsetWeights& weights, size_t first, size_t last,
                                  uint32_t trials, uint64_t seed);

}  // namespace sbn
