#include "metrics/cap_discrepancy.h"

#include <algorithm>
#include <functional>
#include <vector>

#include "metrics/rotation.h"
#include "sets/basic_sets.h"

namespace sbn {

CapDiscrepancy cap_discrepancy(const Points& points, uint32_t centres, uint64_t seed) {
  Rng rng(seed);
  const glm::dmat3 turn = random_rotation(rng);
  Points cs = fibonacci_points(centres);
  for (auto& c : cs) c = turn * c;
  const size_t n = points.size();
  std::vector<CapDiscrepancy> best(cs.size(), CapDiscrepancy{0.0, {0, 0, 1}, 1.0});
#pragma omp parallel
  {
    std::vector<double> d(n);
#pragma omp for schedule(dynamic, 4)
    for (long k = 0; k < long(cs.size()); ++k) {
      for (size_t i = 0; i < n; ++i) d[i] = glm::dot(points[i], cs[k]);
      std::sort(d.begin(), d.end(), std::greater<>());
      CapDiscrepancy b{0.0, cs[k], 1.0};
      for (size_t i = 0; i < n;) {
        size_t e = i;
        while (e < n && d[e] == d[i]) ++e;  // ties: points [i, e) share one height
        double area = (1.0 - d[i]) / 2.0;
        double closed = double(e) / n - area, open = area - double(i) / n;  // cap with / without them
        if (closed > b.sup) b = {closed, cs[k], d[i]};
        if (open > b.sup) b = {open, cs[k], d[i]};
        i = e;
      }
      best[k] = b;
    }
  }
  CapDiscrepancy r = best.empty() ? CapDiscrepancy{0.0, {0, 0, 1}, 1.0} : best[0];
  for (const auto& b : best)
    if (b.sup > r.sup) r = b;
  return r;
}

}  // namespace sbn
