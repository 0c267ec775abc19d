#pragma once
// Separation: the smallest geodesic distance between two points of the set.
#include <cstdint>

#include "sets/point_set.h"

namespace sbn {

struct Separation {
  double angle;   // radians; +infinity for fewer than 2 points
  uint32_t i, j;  // a closest pair (the first in index order), i < j
};

// Exact all-pairs scan (O(N^2), OpenMP). The angle comes from the chord of the coordinate
// differences, 2 asin(|x_i - x_j| / 2), which stays accurate for close pairs where acos of
// the dot product would not.
Separation min_separation(const Points& points);

}  // namespace sbn
