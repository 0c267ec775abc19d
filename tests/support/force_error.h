#pragma once
// How far one set of accelerations is from a reference: the tests' one measure.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <glm/glm.hpp>

namespace sbn::test {

// Worst |a - ref| over particles, relative to the largest |ref|; +inf when any difference
// is not finite (std::max would drop a NaN, and a NaN force must fail every bound).
inline double relative_force_error(const std::vector<glm::dvec3>& a, const std::vector<glm::dvec3>& ref) {
  double worst = 0.0, scale = 0.0;
  for (size_t i = 0; i < ref.size(); ++i) {
    const double d = glm::length(a[i] - ref[i]);
    if (!std::isfinite(d)) return std::numeric_limits<double>::infinity();
    worst = std::max(worst, d);
    scale = std::max(scale, glm::length(ref[i]));
  }
  return worst / scale;
}

}  // namespace sbn::test
