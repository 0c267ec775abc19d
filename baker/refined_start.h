#pragma once
// The start of the sizes above 4096: a smaller table refined by two in spacing. Every eq. 4
// minimum is a hexagonal crystal with defect chains; adding a point at the middle of each of
// its Delaunay edges gives a crystal of four times the points with no long-wavelength density
// fluctuation, so the descent only relaxes locally. From a random start those fluctuations
// relax over thousands of iterations (docs/scaling.md measures both).
#include <cstdint>
#include <vector>

#include "sets/point_set.h"

namespace sbn {

// The size whose table `refine_by_four` starts n from: n / 4 rounded down.
inline uint32_t refinement_parent(uint32_t n) { return n / 4; }

// parent (M points, M >= 4) plus the normalised midpoint of each Delaunay edge (3M - 6 of
// them), plus n - 4M + 6 centroids of the parent's largest triangles (ties by index) to make
// n. Throws std::invalid_argument unless 4M - 6 <= n and the extra points fit.
Points refine_by_four(const Points& parent, uint32_t n);

// sizes plus the sizes their refined starts need (refinement_parent of every size above
// fast_above, recursively), sorted, so parents are baked first. `added` gets those not in sizes.
std::vector<uint32_t> with_refinement_parents(const std::vector<uint32_t>& sizes, uint32_t fast_above,
                                              std::vector<uint32_t>& added);

// Fisher-Yates with the project's generator: the stored order carries nothing of the start.
void seeded_shuffle(Points& points, uint64_t seed);

}  // namespace sbn
