#pragma once
// Pair-correlation function: how pair distances differ from those of uniform random points.
#include <cstdint>
#include <vector>

#include "sets/point_set.h"

namespace sbn {

struct PairCorrelation {
  std::vector<double> edges;    // bins + 1 angles in radians, uniform from 0 to max_angle
  std::vector<uint64_t> pairs;  // unordered pairs whose angle falls in each bin
  std::vector<double> g;        // pairs / the count expected for i.i.d. uniform points
};

// Histogram of pair angles normalised by the uniform expectation N(N-1)/2 * (cos a - cos b)/2
// per bin [a, b): ~1 everywhere for random points, ~0 below the spacing for blue noise.
PairCorrelation pair_correlation(const Points& points, uint32_t bins, double max_angle);

}  // namespace sbn
