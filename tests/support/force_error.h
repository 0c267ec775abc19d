#pragma once
// How far one set of accelerations is from a reference: the tests' one measure.
#include <algorithm>
#include <vector>

#include <glm/glm.hpp>

namespace sbn::test {

// Worst |a - ref| over particles, relative to the largest |ref|.
inline double relative_force_error(const std::vector<glm::dvec3>& a, const std::vector<glm::dvec3>& ref) {
  double worst = 0.0, scale = 0.0;
  for (size_t i = 0; i < ref.size(); ++i) {
    worst = std::max(worst, glm::length(a[i] - ref[i]));
    scale = std::max(scale, glm::length(ref[i]));
  }
  return worst / scale;
}

}  // namespace sbn::test
