#include "metrics/energy.h"

#include <cmath>
#include <vector>

namespace sbn {

double energy(const Points& points) {
  const long n = long(points.size());
  if (n == 0) return 0.0;
  std::vector<double> xs(n), ys(n), zs(n), rows(n);
  for (long i = 0; i < n; ++i) {
    // Normalised in double: float32 inputs are unit only to ~1e-7, and at N = 4096 that
    // much error in the distances moves E^2 (~3e-6) by percents.
    glm::dvec3 u = points[i] / std::sqrt(glm::dot(points[i], points[i]));
    xs[i] = u.x;
    ys[i] = u.y;
    zs[i] = u.z;
  }
#pragma omp parallel for schedule(dynamic, 32)
  for (long i = 0; i < n; ++i) {
    double s = 0.0;
#pragma omp simd reduction(+ : s)
    for (long j = i + 1; j < n; ++j) {
      double dx = xs[i] - xs[j], dy = ys[i] - ys[j], dz = zs[i] - zs[j];
      s += std::sqrt(dx * dx + dy * dy + dz * dz);
    }
    rows[i] = s;
  }
  double sum = 0.0, comp = 0.0;  // Kahan over rows, in a fixed order
  for (long i = 0; i < n; ++i) {
    double y = rows[i] - comp;
    double t = sum + y;
    comp = (t - sum) - y;
    sum = t;
  }
  double e2 = 4.0 / 3.0 - 2.0 * sum / (double(n) * double(n));
  return std::sqrt(std::max(e2, 0.0));
}

}  // namespace sbn
