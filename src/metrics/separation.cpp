#include "metrics/separation.h"

#include <cmath>
#include <limits>
#include <vector>

namespace sbn {

Separation min_separation(const Points& points) {
  const long n = long(points.size());
  constexpr double inf = std::numeric_limits<double>::infinity();
  if (n < 2) return {inf, 0, 0};
  std::vector<double> xs(n), ys(n), zs(n), best(n, inf);
  std::vector<uint32_t> arg(n, 0);
  for (long i = 0; i < n; ++i) xs[i] = points[i].x, ys[i] = points[i].y, zs[i] = points[i].z;
#pragma omp parallel for schedule(dynamic, 32)
  for (long i = 0; i < n - 1; ++i) {
    double m = inf;
#pragma omp simd reduction(min : m)
    for (long j = i + 1; j < n; ++j) {
      double dx = xs[i] - xs[j], dy = ys[i] - ys[j], dz = zs[i] - zs[j];
      m = std::min(m, dx * dx + dy * dy + dz * dz);
    }
    best[i] = m;
    for (long j = i + 1; j < n; ++j) {  // second pass only to name the partner
      double dx = xs[i] - xs[j], dy = ys[i] - ys[j], dz = zs[i] - zs[j];
      if (dx * dx + dy * dy + dz * dz == m) {
        arg[i] = uint32_t(j);
        break;
      }
    }
  }
  long bi = 0;  // rows reduced in order: the result does not depend on the thread count
  for (long i = 1; i < n - 1; ++i)
    if (best[i] < best[bi]) bi = i;
  double chord = std::sqrt(best[bi]);
  return {2.0 * std::asin(std::min(1.0, chord / 2.0)), uint32_t(bi), arg[bi]};
}

}  // namespace sbn
