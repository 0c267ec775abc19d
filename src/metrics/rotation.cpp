#include "metrics/rotation.h"

#include <cmath>
#include <numbers>

namespace sbn {

glm::dmat3 random_rotation(Rng& rng) {
  const double two_pi = 2.0 * std::numbers::pi;
  double u1 = rng.uniform(), u2 = rng.uniform(), u3 = rng.uniform();
  double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
  double w = a * std::sin(two_pi * u2), x = a * std::cos(two_pi * u2);
  double y = b * std::sin(two_pi * u3), z = b * std::cos(two_pi * u3);
  // glm is column-major: m[c][r].
  glm::dmat3 m;
  m[0][0] = 1 - 2 * (y * y + z * z), m[1][0] = 2 * (x * y - z * w), m[2][0] = 2 * (x * z + y * w);
  m[0][1] = 2 * (x * y + z * w), m[1][1] = 1 - 2 * (x * x + z * z), m[2][1] = 2 * (y * z - x * w);
  m[0][2] = 2 * (x * z - y * w), m[1][2] = 2 * (y * z + x * w), m[2][2] = 1 - 2 * (x * x + y * y);
  return m;
}

}  // namespace sbn
