#include "refined_start.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

#include "sets/rng.h"
#include "sphere_delaunay.h"

namespace sbn {

Points refine_by_four(const Points& parent, uint32_t n) {
  const size_t m = parent.size();
  if (m < 4) throw std::invalid_argument("refine_by_four: the parent needs at least 4 points");
  Points unit(parent);
  for (auto& p : unit) p = glm::normalize(p);
  const std::vector<Triangle> triangles = sphere_delaunay(unit);
  const auto edges = delaunay_edges(triangles);
  const size_t base = m + edges.size();
  if (n < base || n - base > triangles.size())
    throw std::invalid_argument("refine_by_four: " + std::to_string(m) + " points refine to " + std::to_string(base) +
                                ", not " + std::to_string(n));
  Points out(unit);
  out.reserve(n);
  for (const auto& [a, b] : edges) out.push_back(glm::normalize(unit[a] + unit[b]));
  // The remaining few go where the parent is thinnest: its largest triangles.
  std::vector<double> area(triangles.size());
  for (size_t t = 0; t < triangles.size(); ++t) {
    const auto& [a, b, c] = triangles[t];
    area[t] = glm::length(glm::cross(unit[b] - unit[a], unit[c] - unit[a]));
  }
  std::vector<size_t> order(triangles.size());
  std::iota(order.begin(), order.end(), size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](size_t x, size_t y) { return area[x] > area[y]; });
  for (size_t k = 0; out.size() < n; ++k) {
    const auto& [a, b, c] = triangles[order[k]];
    out.push_back(glm::normalize(unit[a] + unit[b] + unit[c]));
  }
  return out;
}

std::vector<uint32_t> with_refinement_parents(const std::vector<uint32_t>& sizes, uint32_t fast_above,
                                              std::vector<uint32_t>& added) {
  std::vector<uint32_t> all(sizes);
  for (size_t k = 0; k < all.size(); ++k)
    if (all[k] > fast_above) {
      uint32_t parent = refinement_parent(all[k]);
      if (std::find(all.begin(), all.end(), parent) == all.end()) all.push_back(parent), added.push_back(parent);
    }
  std::sort(all.begin(), all.end());
  std::sort(added.begin(), added.end());
  return all;
}

void seeded_shuffle(Points& points, uint64_t seed) {
  Rng rng(seed);
  for (size_t i = points.size(); i > 1; --i) {
    // Multiply-shift to [0, i): a bias of i / 2^64.
    size_t j = size_t((unsigned __int128)rng.next_u64() * i >> 64);
    std::swap(points[i - 1], points[j]);
  }
}

}  // namespace sbn
