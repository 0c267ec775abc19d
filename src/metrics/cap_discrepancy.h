#pragma once
// Spherical cap discrepancy (sup norm): max over caps C of |#(points in C)/N - area(C)/(4 pi)|.
#include <cstdint>

#include "sets/point_set.h"

namespace sbn {

struct CapDiscrepancy {
  double sup;         // the largest |count fraction - area fraction| found
  glm::dvec3 centre;  // the cap attaining it: {x : x . centre >= height} (or > height)
  double height;
};

// A lower bound on the true sup: `centres` cap centres (spherical Fibonacci, turned by a
// rotation drawn from Rng(seed) so they do not align with the sets being measured), and for
// each centre every height, exactly: sorting the dot products, the sup over heights is at a
// dot value, with the cap either closed or open there. O(centres * N log N), OpenMP.
CapDiscrepancy cap_discrepancy(const Points& points, uint32_t centres = 1024, uint64_t seed = 0x5bd1e995);

}  // namespace sbn
