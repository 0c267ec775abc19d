#include "simulation/progressive_descent.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "metrics/energy.h"
#include "metrics/prefix_energy.h"
#include "simulation/chord_sum.h"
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

// f(y) = sum_k a_k E_k^2 with a_k = w_k / (E*_k^2 sum w) and E_k^2 = 4/3 - S_k / k^2, S_k the
// ordered-pair chord sum of the first k points. So f = (4/3) sum a_k - sum_{i<j} 2 c_j r_ij
// with c_j = sum_{k > j} a_k / k^2: one weighted pair sum.
struct Problem {
  size_t n;
  Soa unit, grad;
  std::vector<double> later_weight;
  double constant = 0;
  Problem(size_t n_, const std::vector<double>& w) : n(n_), unit(n_), grad(n_), later_weight(n_, 0.0) {
    double total = 0;
    for (double x : w) total += x;
    if (!(total > 0)) throw std::invalid_argument("descend_progressive: all prefix weights are zero");
    double tail = 0;
    for (size_t k = n; k >= 1; --k) {  // later_weight[j] sums the prefixes k >= j + 1
      double target = conjectured_optimum(k);
      double a = w[k - 1] / (target * target * total);
      constant += a * 4.0 / 3.0;
      tail += a / (double(k) * double(k));
      later_weight[k - 1] = tail;
    }
  }
};

double objective(const Points& points, const std::vector<double>& w) {
  std::vector<double> e = prefix_energies(points);
  double total = 0, f = 0;
  for (size_t k = 1; k <= points.size(); ++k) {
    if (w[k - 1] == 0) continue;
    double r = e[k - 1] / conjectured_optimum(k);
    f += w[k - 1] * r * r;
    total += w[k - 1];
  }
  return f / total;
}

double since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

ProgressiveResult descend_progressive(const Points& start, const std::vector<double>& weights,
                                      const ProgressiveSettings& s) {
  const size_t n = start.size();
  if (n < 2) throw std::invalid_argument("descend_progressive: needs at least 2 points");
  if (weights.size() != n) throw std::invalid_argument("descend_progressive: one weight per prefix size");
  auto t0 = std::chrono::steady_clock::now();
  const Problem pr(n, weights);
  SphereObjective f = [&pr](const Soa& unit, Soa& grad) {
    double sum = weighted_chord_sum_and_gradient(unit, pr.later_weight, grad);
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
  r.objective_before = objective(start, weights);
  r.points = std::move(run.points);
  r.stop = run.stop;
  r.objective_after = objective(r.points, weights);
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
