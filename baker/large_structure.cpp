#include "large_structure.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>
#include <vector>

#include "metrics/point_grid.h"

namespace sbn {
namespace {

double mean_spacing(size_t n) { return std::sqrt(4 * std::numbers::pi / double(n)); }

// The m nearest others of point i by squared chord (ties by index) as d's first m entries,
// found within a radius that doubles from 2 spacings until it holds m others.
void nearest_others(const Points& p, const PointGrid& grid, size_t i, size_t m,
                    std::vector<std::pair<double, uint32_t>>& d) {
  for (double radius = 2 * mean_spacing(p.size());; radius *= 2) {
    d.clear();
    grid.for_each_within(p[i], radius, [&](uint32_t j) {
      if (j == i) return;
      glm::dvec3 v = p[i] - p[j];
      d.push_back({glm::dot(v, v), j});
    });
    // Enough only if the m-th nearest lies inside the radius (nothing outside is closer).
    if (d.size() >= m || radius > 4) break;
  }
  std::partial_sort(d.begin(), d.begin() + m, d.end());
}

// Unordered k-nearest-neighbour pairs, sorted: for each point the k nearest (nearest_others).
std::vector<std::pair<uint32_t, uint32_t>> knn_pairs(const Points& p, uint32_t k) {
  const size_t n = p.size();
  PointGrid grid(p, 2 * mean_spacing(n));
  std::vector<std::pair<uint32_t, uint32_t>> pairs;
  pairs.reserve(n * k);
  std::vector<std::pair<double, uint32_t>> d;
  const size_t m = std::min<size_t>(k, n - 1);
  for (size_t i = 0; i < n; ++i) {
    nearest_others(p, grid, i, m, d);
    for (size_t q = 0; q < m; ++q) pairs.push_back(std::minmax(uint32_t(i), d[q].second));
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  return pairs;
}

}  // namespace

double neighbour_memory_local(const Points& now, const Points& start, uint32_t k) {
  if (now.size() != start.size()) throw std::invalid_argument("neighbour_memory: sets differ in size");
  if (now.size() < 2) throw std::invalid_argument("neighbour_memory: needs at least 2 points");
  auto a = knn_pairs(now, k), b = knn_pairs(start, k);
  std::vector<std::pair<uint32_t, uint32_t>> common;
  std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(common));
  const double chance = std::min(1.0, double(k) / double(now.size() - 1));
  if (chance >= 1) return 1;
  return (double(common.size()) / double(a.size()) - chance) / (1 - chance);
}

double antipodal_fraction_local(const Points& points) {
  const size_t n = points.size();
  if (n < 2) return 0;
  const double tol = 0.01 * std::sqrt(4.0 * std::numbers::pi / double(n));
  PointGrid grid(points, std::sqrt(4.0 * std::numbers::pi / double(n)));
  size_t paired = 0;
  for (size_t i = 0; i < n; ++i) {
    bool found = false;
    // The brute force counts |p_j + p_i| < tol strictly; the grid query is <=, so re-test.
    grid.for_each_within(-points[i], tol, [&](uint32_t j) {
      if (j != i && glm::length(points[j] + points[i]) < tol) found = true;
    });
    paired += found;
  }
  return double(paired) / double(n);
}

OrderMixing order_mixing(const Points& points) {
  const size_t n = points.size();
  if (n < 4) throw std::invalid_argument("order_mixing: needs at least 4 points");
  PointGrid grid(points, 2 * mean_spacing(n));
  std::vector<uint32_t> nearest(n);
  std::vector<std::pair<double, uint32_t>> d;
  for (size_t i = 0; i < n; ++i) {
    nearest_others(points, grid, i, 1, d);
    nearest[i] = d[0].second;
  }
  // part(i) names the index class; count the points whose nearest neighbour is in another.
  auto split = [&](auto part, double& ratio) {
    double crossed = 0, expected = 0, variance = 0;
    size_t own[2] = {0, 0};
    for (size_t i = 0; i < n; ++i) ++own[part(i)];
    for (size_t i = 0; i < n; ++i) {
      const double p = double(n - own[part(i)]) / double(n - 1);
      crossed += part(i) != part(nearest[i]);
      expected += p, variance += p * (1 - p);
    }
    ratio = crossed / expected;
    return std::abs(crossed - expected) / std::sqrt(variance);
  };
  OrderMixing m;
  double zh = split([&](size_t i) { return int(i >= n / 2); }, m.halves);
  double zp = split([](size_t i) { return int(i & 1); }, m.parity);
  m.z = std::max(zh, zp);
  return m;
}

StructureReport measure_structure_large(const Points& points, const Points& start, const OrderMixing& order) {
  StructureReport r;
  r.roughness = -1;
  r.roughness_judged = false;
  r.antipodal = antipodal_fraction_local(points);
  r.memory = neighbour_memory_local(points, start);
  r.structured = order.z > kMaxOrderZ;
  r.verdict = r.structured ? "structured: the stored order follows position" : "structure-free";
  return r;
}

}  // namespace sbn
