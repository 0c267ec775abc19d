#include "metrics/prefix_energy.h"

#include <algorithm>
#include <cmath>

namespace sbn {

std::vector<double> prefix_energies(const Points& points) {
  const long n = long(points.size());
  std::vector<double> xs(n), ys(n), zs(n), column(n, 0.0);
  for (long i = 0; i < n; ++i) {
    glm::dvec3 u = points[i] / std::sqrt(glm::dot(points[i], points[i]));
    xs[i] = u.x, ys[i] = u.y, zs[i] = u.z;
  }
  // column[j] = sum_{i<j} |x_i - x_j|: what point j adds to every prefix that holds it.
#pragma omp parallel for schedule(dynamic, 32)
  for (long j = 1; j < n; ++j) {
    double s = 0.0;
#pragma omp simd reduction(+ : s)
    for (long i = 0; i < j; ++i) {
      double dx = xs[i] - xs[j], dy = ys[i] - ys[j], dz = zs[i] - zs[j];
      s += std::sqrt(dx * dx + dy * dy + dz * dz);
    }
    column[j] = s;
  }
  std::vector<double> out(n);
  double sum = 0.0, comp = 0.0;  // Kahan over the columns, in order
  for (long k = 1; k <= n; ++k) {
    double y = column[k - 1] - comp, t = sum + y;
    comp = (t - sum) - y;
    sum = t;
    double e2 = 4.0 / 3.0 - 2.0 * sum / (double(k) * double(k));
    out[k - 1] = std::sqrt(std::max(e2, 0.0));
  }
  return out;
}

}  // namespace sbn
