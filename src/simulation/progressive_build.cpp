#include "simulation/progressive_build.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "sets/basic_sets.h"
#include "sets/rng.h"
#include "simulation/order_swaps.h"

namespace sbn {

void insert_in_gaps(Points& points, uint32_t count, uint32_t candidates, uint64_t seed) {
  Points pool = random_points(count * std::max(candidates, 1u), seed);
  size_t next = 0;
  for (uint32_t added = 0; added < count; ++added) {
    glm::dvec3 best{};
    double best_gap = -1;
    for (uint32_t c = 0; c < std::max(candidates, 1u); ++c) {
      const glm::dvec3& q = pool[next++];
      double nearest = 4.0;  // squared chord, at most 4
      for (const auto& p : points) {
        glm::dvec3 d = p - q;
        nearest = std::min(nearest, glm::dot(d, d));
        if (nearest <= best_gap) break;  // cannot win any more
      }
      if (nearest > best_gap) best_gap = nearest, best = q;
    }
    points.push_back(best);
  }
}

namespace {

double chord_sum_to(const Points& points, const glm::dvec3& q) {
  double s = 0;
  for (const auto& p : points) s += glm::length(q - p);
  return s;
}

// A few steps of projected gradient ascent of the summed chord from q, each kept only if it
// gains: the pool's best is within a pool spacing of the maximum, this closes that gap.
glm::dvec3 refine_greedy(const Points& points, glm::dvec3 q, double step) {
  double best = chord_sum_to(points, q);
  for (int it = 0; it < 12 && step > 1e-7; ++it) {
    glm::dvec3 g{0.0};
    for (const auto& p : points) {
      glm::dvec3 d = q - p;
      double r = glm::length(d);
      if (r > 0) g += d / r;
    }
    g -= glm::dot(g, q) * q;  // tangent part
    double gl = glm::length(g);
    if (!(gl > 0)) break;
    glm::dvec3 c = glm::normalize(q + (step / gl) * g);
    double v = chord_sum_to(points, c);
    if (v > best)
      best = v, q = c, step *= 1.5;
    else
      step *= 0.3;
  }
  return q;
}

}  // namespace

void insert_greedy(Points& points, uint32_t count, uint32_t pool_size, uint64_t seed) {
  if (pool_size < 1) throw std::invalid_argument("insert_greedy: the pool needs at least one point");
  const Points pool = random_points(pool_size, seed);
  const long m = long(pool.size());
  std::vector<double> sum(size_t(m), 0.0);  // summed chord from each pool point to the set
#pragma omp parallel for schedule(static)
  for (long c = 0; c < m; ++c) sum[size_t(c)] = chord_sum_to(points, pool[size_t(c)]);
  const double spacing = std::sqrt(4.0 * std::numbers::pi / double(m));
  for (uint32_t added = 0; added < count; ++added) {
    long pick = 0;
    for (long c = 1; c < m; ++c)
      if (sum[size_t(c)] > sum[size_t(pick)]) pick = c;
    glm::dvec3 q = points.empty() ? pool[size_t(pick)] : refine_greedy(points, pool[size_t(pick)], spacing);
    points.push_back(q);
#pragma omp parallel for schedule(static)
    for (long c = 0; c < m; ++c) sum[size_t(c)] += glm::length(pool[size_t(c)] - q);
  }
}

namespace {

// Descends the points again under `w` and adds the run to the level's record `r`, whose
// objective stays that of the level's base weights.
void descend_again(Points& points, const SubsetWeights& w, const SubsetWeights& base, const ProgressiveSettings& s,
                   ProgressiveResult& r) {
  ProgressiveResult again = descend_progressive(points, w, s);
  points = std::move(again.points);
  r.iterations += again.iterations, r.evaluations += again.evaluations, r.seconds += again.seconds;
  r.stop = again.stop;
  r.objective_after = progressive_objective(points, base);
}

}  // namespace

ProgressiveBuild build_progressive(uint32_t n, const ProgressiveOptions& o) {
  if (n < 2) throw std::invalid_argument("build_progressive: needs at least 2 points");
  if (o.first_level < 2) throw std::invalid_argument("build_progressive: the first level needs at least 2 points");
  auto t0 = std::chrono::steady_clock::now();
  std::vector<uint32_t> sizes;
  if (!(o.growth > 1.0)) throw std::invalid_argument("build_progressive: levels must grow");
  for (double s = std::min(o.first_level, n); s < n; s = std::max(s + 1, std::ceil(s * o.growth)))
    sizes.push_back(uint32_t(s));
  sizes.push_back(n);

  ProgressiveBuild b;
  ProgressiveSettings settings = o.descent;
  settings.on_iteration = nullptr;
  for (size_t level = 0; level < sizes.size(); ++level) {
    uint32_t size = sizes[level];
    const uint32_t add = size - uint32_t(b.points.size());
    if (o.insertion == Insertion::GreedySum)
      insert_greedy(b.points, add, o.pool, o.seed + level);
    else if (level == 0)
      b.points = random_points(size, o.seed);
    else
      insert_in_gaps(b.points, add, o.candidates, o.seed + level);
    // The full-set weight belongs to the table's N only: given to every level's top it pulls
    // each power of two towards its own standalone optimum at the cost of the one before.
    PrefixWeights weights = o.weights;
    if (level + 1 < sizes.size()) weights.full_set = 0;
    settings.frozen = o.movable_levels > 0 && level >= o.movable_levels ? sizes[level - o.movable_levels] : 0;
    ProgressiveResult r = descend_progressive(b.points, subset_weights(size, weights), settings);
    b.points = std::move(r.points);
    for (uint32_t pass = 0; pass < o.reorder_passes && level > 0; ++pass) {
      order_tail_by_elimination(b.points, sizes[level - 1]);
      descend_again(b.points, subset_weights(size, weights), subset_weights(size, weights), settings, r);
    }
    SubsetEmphasis emphasis(size, weights, o.targets, o.emphasis_power);
    for (uint32_t round = 0; round < o.emphasis_rounds; ++round) {
      emphasis.update(b.points);
      descend_again(b.points, emphasis.weights(), subset_weights(size, weights), settings, r);
    }
    if (o.swap_trials > 0 && level > 0) {
      const SubsetWeights w = o.emphasis_rounds > 0 ? emphasis.weights() : subset_weights(size, weights);
      const size_t first = sizes[level - 1];
      improve_order_by_swaps(b.points, w, first, size, o.swap_trials * uint32_t(size - first), o.seed * 7919 + level);
      descend_again(b.points, w, subset_weights(size, weights), settings, r);
    }
    // A limit on the last level's full set: while it is above, raise its weight and descend again.
    for (uint32_t t = 0; level + 1 == sizes.size() && weights.full_set > 0 && o.emphasis_rounds > 0 &&
                         t < o.targets.full_limit_tries && emphasis.full_to_standalone(b.points) > o.targets.full_limit;
         ++t) {
      emphasis.press_full(4.0);
      descend_again(b.points, emphasis.weights(), subset_weights(size, weights), settings, r);
    }
    ProgressiveLevel l{size, r.iterations, r.evaluations, r.stop, r.objective_before, r.objective_after, r.seconds};
    b.levels.push_back(l);
    if (o.log) {
      char line[160];
      std::snprintf(line, sizeof line, "level %u: objective %.6f -> %.6f, %u iterations (%s), %.1f s", size,
                    l.objective_before, l.objective_after, l.iterations, l.stop.c_str(), l.seconds);
      o.log(line);
    }
  }
  for (uint32_t pass = 0; pass < o.final_passes && sizes.size() > 1; ++pass) {
    for (size_t level = 1; level < sizes.size(); ++level) {
      Points prefix(b.points.begin(), b.points.begin() + sizes[level]);
      order_tail_by_elimination(prefix, sizes[level - 1]);
      std::copy(prefix.begin(), prefix.end(), b.points.begin());
    }
    ProgressiveResult r = descend_progressive(b.points, subset_weights(n, o.weights), settings);
    b.points = std::move(r.points);
    ProgressiveLevel l{
        n, r.iterations, r.evaluations, "final pass: " + r.stop, r.objective_before, r.objective_after, r.seconds};
    b.levels.push_back(l);
  }
  b.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return b;
}

Points order_by_elimination(const Points& points) {
  Points ordered = points;
  order_tail_by_elimination(ordered, 0);
  return ordered;
}

void order_tail_by_elimination(Points& points, size_t first) {
  const size_t n = points.size();
  if (first >= n) return;
  std::vector<double> row(n, 0.0);  // for tail points: sum of chords to the points still in the set
  for (size_t i = first; i < n; ++i)
    for (size_t j = 0; j < n; ++j)
      if (i != j) row[i] += glm::length(points[i] - points[j]);
  std::vector<bool> gone(n, false);
  Points reversed;
  for (size_t left = n - first; left > 0; --left) {
    size_t pick = n;
    for (size_t i = first; i < n; ++i)
      if (!gone[i] && (pick == n || row[i] < row[pick])) pick = i;
    gone[pick] = true;
    reversed.push_back(points[pick]);
    for (size_t i = first; i < n; ++i)
      if (!gone[i]) row[i] -= glm::length(points[i] - points[pick]);
  }
  for (size_t i = 0; i < reversed.size(); ++i) points[n - 1 - i] = reversed[i];
}

}  // namespace sbn
