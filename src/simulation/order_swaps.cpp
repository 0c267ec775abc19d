#include "simulation/order_swaps.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sets/rng.h"

namespace sbn {

namespace {

double pair_weight(const PairWeights& w, size_t i, size_t j) {
  return i < j ? w.at(uint32_t(i), uint32_t(j)) : w.at(uint32_t(j), uint32_t(i));
}

// The objective is constant - sum_{i != j} weight(i, j) |x_i - x_j|. Swapping the points A at
// a and B at b changes it by -2 sum_{j != a, b} (weight(a, j) - weight(b, j)) (|B - x_j| - |A - x_j|):
// the pair (a, b) itself keeps its chord and its weight.
double swap_change(const Points& p, const PairWeights& w, size_t a, size_t b) {
  const glm::dvec3 A = p[a], B = p[b];
  double s = 0;
  for (size_t j = 0; j < p.size(); ++j) {
    if (j == a || j == b) continue;
    const double dw = pair_weight(w, a, j) - pair_weight(w, b, j);
    if (dw == 0) continue;
    s += dw * (glm::length(B - p[j]) - glm::length(A - p[j]));
  }
  return -2.0 * s;
}

}  // namespace

SwapSearch improve_order_by_swaps(Points& points, const SubsetWeights& weights, size_t first, size_t last,
                                  uint32_t trials, uint64_t seed) {
  if (first > last || last > points.size())
    throw std::invalid_argument("improve_order_by_swaps: range outside the points");
  SwapSearch r;
  r.objective_before = progressive_objective(points, weights);
  r.objective_after = r.objective_before;
  const size_t span = last - first;
  if (span < 2 || trials == 0) return r;
  const PairWeights w = progressive_pair_weights(points.size(), weights);
  Rng rng(seed);
  for (uint32_t t = 0; t < trials; ++t) {
    size_t a = first + size_t(rng.uniform() * double(span)), b = first + size_t(rng.uniform() * double(span - 1));
    if (b >= a) ++b;  // b != a, uniform over the other positions
    ++r.tried;
    if (swap_change(points, w, a, b) < 0) {
      std::swap(points[a], points[b]);
      ++r.taken;
    }
  }
  r.objective_after = progressive_objective(points, weights);
  return r;
}

}  // namespace sbn
