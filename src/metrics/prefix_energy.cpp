#include "metrics/prefix_energy.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "util/conjectured_optimum.h"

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

PrefixRatios prefix_ratios(const std::vector<double>& energies, uint32_t from) {
  const size_t n = energies.size();
  if (from < 1 || from > n) throw std::invalid_argument("prefix_ratios: from must be in 1..N");
  PrefixRatios r;
  for (size_t k = from; k <= n; ++k) {
    double x = energies[k - 1] / conjectured_optimum(k);
    r.ratio.push_back(x);
    if (x > r.worst) r.worst = x, r.worst_k = uint32_t(k);
  }
  std::vector<double> sorted = r.ratio;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  r.median = sorted[sorted.size() / 2];
  return r;
}

}  // namespace sbn
