#include "simulation/progressive_descent.h"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "metrics/energy.h"
#include "metrics/prefix_energy.h"
#include "simulation/block_chord_sum.h"
#include "simulation/sphere_lbfgs.h"
#include "util/conjectured_optimum.h"

namespace sbn {

std::vector<double> prefix_weights(size_t n, const PrefixWeights& w) {
  std::vector<double> out(n, 0.0);
  double others = 0;
  for (size_t k = std::max<size_t>(w.min_prefix, 1); k <= n; ++k) {
    // A power of two weighs like a share of the in-between prefixes before it, so the
    // balance is the same at every scale (a fixed extra would fade as the levels grow).
    out[k - 1] = w.every_prefix + ((k & (k - 1)) == 0 ? w.power_of_two * double(k / 2) : 0.0);
    others += out[k - 1];
  }
  if (n > 0) out[n - 1] += w.full_set * others;
  return out;
}

namespace {

size_t complete_blocks(size_t n, size_t m) { return m < 63 ? n >> m : 0; }

double block_weight(const SubsetWeights& w, size_t m, size_t t) {
  return m < w.block.size() && t < w.block[m].size() ? w.block[m][t] : 0.0;
}

double total_weight(size_t n, const SubsetWeights& w) {
  double total = 0;
  for (double x : w.prefix) total += x;
  for (size_t m = 0; m < w.block.size(); ++m)
    for (size_t t = 0; t < complete_blocks(n, m); ++t) total += block_weight(w, m, t);
  return total;
}

}  // namespace

SubsetWeights subset_weights(size_t n, const PrefixWeights& w) {
  SubsetWeights out{prefix_weights(n, w), std::vector<std::vector<double>>(n > 1 ? std::bit_width(n - 1) + 1 : 1)};
  for (size_t m = 0, k = 1; k < n; ++m, k *= 2)
    if (k >= w.min_prefix && 2 * k <= n && w.block > 0) out.block[m].assign(n / k, w.block * double(k / 2));
  return out;
}

// f(y) = sum a E^2 over the weighted subsets with a = w / (E*^2 sum w), and E^2 = 4/3 - S / k^2
// for a subset of k points, S its ordered-pair chord sum. So f = (4/3) sum a minus the pair
// sum of 2 r_ij times the a / k^2 of every subset that holds the pair: for prefixes that is
// c_j = sum_{k > j} a_k / k^2, for blocks a sum over the levels the pair shares.
PairWeights progressive_pair_weights(size_t n, const SubsetWeights& w, double* constant_out) {
  const double total = total_weight(n, w);
  if (!(total > 0)) throw std::invalid_argument("descend_progressive: all weights are zero");
  PairWeights pair;
  double constant = 0;
  pair.later.assign(n, 0.0);
  double tail = 0;
  for (size_t k = n; k >= 1; --k) {  // later[j] sums the prefixes k >= j + 1
    double target = conjectured_optimum(k);
    double a = w.prefix[k - 1] / (target * target * total);
    constant += a * 4.0 / 3.0;
    tail += a / (double(k) * double(k));
    pair.later[k - 1] = tail;
  }
  pair.levels = n > 1 ? int(std::bit_width(n - 1)) : 0;
  const size_t stride = size_t(pair.levels) + 1;
  pair.shared.assign(n * stride, 0.0);
  for (size_t m = 0; m < w.block.size() && m <= size_t(pair.levels); ++m) {
    const double k = double(size_t(1) << m), target = conjectured_optimum(size_t(1) << m);
    for (size_t t = 0; t < complete_blocks(n, m); ++t) {
      const double a = block_weight(w, m, t) / (target * target * total);
      if (a == 0) continue;
      constant += a * 4.0 / 3.0;
      for (size_t i = t << m; i < (t + 1) << m; ++i)
        for (size_t level = 0; level <= m; ++level) pair.shared[i * stride + level] += a / (k * k);
    }
  }
  if (constant_out) *constant_out = constant;
  return pair;
}

namespace {

struct Problem {
  PairWeights pair;
  double constant = 0;
  Problem(size_t n, const SubsetWeights& w) { pair = progressive_pair_weights(n, w, &constant); }
};

double since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

double progressive_objective(const Points& points, const SubsetWeights& w) {
  const size_t n = points.size();
  std::vector<double> e = prefix_energies(points);
  double f = 0;
  for (size_t k = 1; k <= n; ++k) {
    if (w.prefix[k - 1] == 0) continue;
    double r = e[k - 1] / conjectured_optimum(k);
    f += w.prefix[k - 1] * r * r;
  }
  for (size_t m = 0; m < w.block.size(); ++m) {
    if (w.block[m].empty() || complete_blocks(n, m) == 0) continue;
    std::vector<double> b = block_energies(points, uint32_t(1) << m);
    for (size_t t = 0; t < b.size(); ++t) {
      double r = b[t] / conjectured_optimum(size_t(1) << m);
      f += block_weight(w, m, t) * r * r;
    }
  }
  return f / total_weight(n, w);
}

ProgressiveResult descend_progressive(const Points& start, const std::vector<double>& prefix_weights,
                                      const ProgressiveSettings& s) {
  return descend_progressive(start, SubsetWeights{prefix_weights, {}}, s);
}

ProgressiveResult descend_progressive(const Points& start, const SubsetWeights& weights, const ProgressiveSettings& s) {
  const size_t n = start.size();
  if (n < 2) throw std::invalid_argument("descend_progressive: needs at least 2 points");
  if (weights.prefix.size() != n) throw std::invalid_argument("descend_progressive: one weight per prefix size");
  auto t0 = std::chrono::steady_clock::now();
  const Problem pr(n, weights);
  SphereObjective f = [&pr](const Soa& unit, Soa& grad) {
    double sum = pair_weighted_chord_sum_and_gradient(unit, pr.pair, grad);
    for (size_t i = 0; i < grad.x.size(); ++i) grad.x[i] = -grad.x[i], grad.y[i] = -grad.y[i], grad.z[i] = -grad.z[i];
    return pr.constant - sum;
  };
  SphereLbfgsSettings ls;
  ls.memory = s.memory;
  ls.max_iterations = s.max_iterations;
  ls.past = 10;
  ls.delta = std::max(1e-15, s.objective_stall);
  ls.frozen = std::min<size_t>(s.frozen, n);
  ls.on_iteration = s.on_iteration;
  SphereLbfgsResult run = minimize_on_sphere(start, f, ls, "descend_progressive");

  ProgressiveResult r;
  r.objective_before = progressive_objective(start, weights);
  r.points = std::move(run.points);
  r.stop = run.stop;
  r.objective_after = progressive_objective(r.points, weights);
  if (!(r.objective_after <= r.objective_before)) {  // never hand back a worse set
    r.points.assign(start.begin(), start.end());
    for (auto& p : r.points) p = glm::normalize(p);
    r.objective_after = r.objective_before;
  }
  r.iterations = run.iterations;
  r.evaluations = run.evaluations;
  r.seconds = since(t0);
  return r;
}

}  // namespace sbn
