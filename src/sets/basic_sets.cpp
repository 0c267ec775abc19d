#include "sets/basic_sets.h"

#include <cmath>
#include <numbers>

#include "sets/rng.h"

namespace sbn {

Points random_points(uint32_t n, uint64_t seed) {
  Rng rng(seed);
  Points p;
  p.reserve(n);
  while (p.size() < n) {
    glm::dvec3 v(2.0 * rng.uniform() - 1.0, 2.0 * rng.uniform() - 1.0, 2.0 * rng.uniform() - 1.0);
    double r2 = v.x * v.x + v.y * v.y + v.z * v.z;
    if (r2 > 1.0 || r2 < 1e-6) continue;  // outside the ball, or too close to 0 to normalise well
    p.push_back(v / std::sqrt(r2));
  }
  return p;
}

Points fibonacci_points(uint32_t n) {
  const double inv_golden = 0.6180339887498948482;  // 1/phi = phi - 1
  const double two_pi = 2.0 * std::numbers::pi;
  Points p(n);
  for (uint32_t i = 0; i < n; ++i) {
    double z = 1.0 - (2.0 * i + 1.0) / n;
    double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    double frac = std::fmod(i * inv_golden, 1.0);  // keeps phi accurate for large i
    double phi = two_pi * frac;
    p[i] = glm::dvec3(r * std::cos(phi), r * std::sin(phi), z);
  }
  return p;
}

}  // namespace sbn
