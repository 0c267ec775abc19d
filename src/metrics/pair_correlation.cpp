#include "metrics/pair_correlation.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace sbn {
namespace {}

PairCorrelation pair_correlation(const Points& points, uint32_t bins, double max_angle) {
  if (max_angle > std::numbers::pi && max_angle < std::numbers::pi + 1e-9)
    max_angle = std::numbers::pi;  // pi typed with a few digits
  if (bins == 0) throw std::invalid_argument("pair correlation needs at least 1 bin");
  if (!(max_angle > 0.0 && max_angle <= std::numbers::pi))
    throw std::invalid_argument("pair correlation range must be in (0, pi]");
  const long n = long(points.size());
  const double width = max_angle / bins;
  // Pairs farther than max_angle are skipped by their squared chord, before any asin.
  const double c2max = max_angle >= std::numbers::pi ? 4.0 : std::pow(2.0 * std::sin(max_angle / 2.0), 2);
  std::vector<uint64_t> total(bins, 0);
#pragma omp parallel
  {
    std::vector<uint64_t> h(bins, 0);
#pragma omp for schedule(dynamic, 32) nowait
    for (long i = 0; i < n; ++i)
      for (long j = i + 1; j < n; ++j) {
        glm::dvec3 d = points[i] - points[j];
        double c2 = d.x * d.x + d.y * d.y + d.z * d.z;
        if (c2 > c2max) continue;
        double theta = 2.0 * std::asin(std::min(1.0, std::sqrt(c2) / 2.0));
        if (theta > max_angle) continue;
        ++h[std::min<size_t>(bins - 1, size_t(theta / width))];
      }
#pragma omp critical
    for (uint32_t k = 0; k < bins; ++k) total[k] += h[k];  // integer sums: order does not matter
  }
  PairCorrelation r;
  r.pairs = total;
  const double pairs = 0.5 * double(n) * double(n - 1);
  for (uint32_t k = 0; k <= bins; ++k) r.edges.push_back(k == bins ? max_angle : k * width);
  for (uint32_t k = 0; k < bins; ++k) {
    double lo = r.edges[k], hi = r.edges[k + 1];
    // (cos lo - cos hi) / 2 as a product of sines: no cancellation for narrow bins near 0.
    double expected = pairs * std::sin((lo + hi) / 2.0) * std::sin((hi - lo) / 2.0);
    r.g.push_back(expected > 0 ? double(total[k]) / expected : 0.0);
  }
  return r;
}

}  // namespace sbn
