#include "simulation/progressive_descent.h"

#include <lbfgs.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "metrics/energy.h"
#include "metrics/prefix_energy.h"
#include "simulation/chord_sum.h"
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
  size_t frozen = 0;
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

lbfgsfloatval_t evaluate(void* instance, const lbfgsfloatval_t* y, lbfgsfloatval_t* g, const int,
                         const lbfgsfloatval_t) {
  auto& pr = *static_cast<Problem*>(instance);
  std::vector<double> len(pr.n);
  for (size_t i = 0; i < pr.n; ++i) {
    double a = y[3 * i], b = y[3 * i + 1], c = y[3 * i + 2];
    len[i] = std::sqrt(a * a + b * b + c * c);
    pr.unit.x[i] = a / len[i], pr.unit.y[i] = b / len[i], pr.unit.z[i] = c / len[i];
  }
  double sum = weighted_chord_sum_and_gradient(pr.unit, pr.later_weight, pr.grad);
  for (size_t i = 0; i < pr.n; ++i) {
    if (i < pr.frozen) {
      g[3 * i] = g[3 * i + 1] = g[3 * i + 2] = 0;
      continue;
    }
    double gx = -pr.grad.x[i], gy = -pr.grad.y[i], gz = -pr.grad.z[i];
    double ux = pr.unit.x[i], uy = pr.unit.y[i], uz = pr.unit.z[i];
    double radial = gx * ux + gy * uy + gz * uz;
    g[3 * i] = (gx - radial * ux) / len[i];
    g[3 * i + 1] = (gy - radial * uy) / len[i];
    g[3 * i + 2] = (gz - radial * uz) / len[i];
  }
  return pr.constant - sum;
}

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
  Problem pr(n, weights);
  pr.frozen = std::min<size_t>(s.frozen, n);
  lbfgsfloatval_t* y = lbfgs_malloc(int(3 * n));
  if (!y) throw std::bad_alloc();
  for (size_t i = 0; i < n; ++i) {
    glm::dvec3 u = glm::normalize(start[i]);
    y[3 * i] = u.x, y[3 * i + 1] = u.y, y[3 * i + 2] = u.z;
  }
  lbfgs_parameter_t param;
  lbfgs_parameter_init(&param);
  param.m = int(s.memory);
  param.epsilon = 0;
  param.past = 10;
  param.delta = std::max(1e-15, s.objective_stall);
  param.max_iterations = int(s.max_iterations);
  struct Count {
    uint32_t evaluations = 0, iterations = 0;
    Problem* pr;
    const ProgressiveSettings* settings;
    std::chrono::steady_clock::time_point t0;
  } count{0, 0, &pr, &s, t0};
  auto eval = [](void* inst, const lbfgsfloatval_t* x, lbfgsfloatval_t* g, const int m, const lbfgsfloatval_t step) {
    auto* c = static_cast<Count*>(inst);
    ++c->evaluations;
    return evaluate(c->pr, x, g, m, step);
  };
  auto progress = [](void* inst, const lbfgsfloatval_t*, const lbfgsfloatval_t*, const lbfgsfloatval_t fx,
                     const lbfgsfloatval_t, const lbfgsfloatval_t, const lbfgsfloatval_t, int, int k, int) {
    auto* c = static_cast<Count*>(inst);
    c->iterations = uint32_t(k);
    if (c->settings->on_iteration) c->settings->on_iteration(uint32_t(k), fx, since(c->t0));
    return 0;
  };
  lbfgsfloatval_t f = 0;
  int rc = lbfgs(int(3 * n), y, &f, eval, progress, &count, &param);

  ProgressiveResult r;
  r.objective_before = objective(start, weights);
  r.points.resize(n);
  for (size_t i = 0; i < n; ++i) r.points[i] = glm::normalize(glm::dvec3(y[3 * i], y[3 * i + 1], y[3 * i + 2]));
  lbfgs_free(y);
  if (rc == LBFGS_SUCCESS || rc == LBFGS_STOP || rc == LBFGS_ALREADY_MINIMIZED)
    r.stop = "converged";
  else if (rc == LBFGSERR_MAXIMUMITERATION)
    r.stop = "iteration-limit";
  else if (rc == LBFGSERR_ROUNDING_ERROR || rc == LBFGSERR_MAXIMUMLINESEARCH || rc == LBFGSERR_MINIMUMSTEP ||
           rc == LBFGSERR_MAXIMUMSTEP || rc == LBFGSERR_WIDTHTOOSMALL)
    r.stop = "precision-limit";
  else
    throw std::runtime_error("descend_progressive: L-BFGS failed (liblbfgs code " + std::to_string(rc) + ")");
  r.objective_after = objective(r.points, weights);
  if (!(r.objective_after <= r.objective_before)) {  // never hand back a worse set
    r.points.assign(start.begin(), start.end());
    for (auto& p : r.points) p = glm::normalize(p);
    r.objective_after = r.objective_before;
  }
  r.iterations = count.iterations;
  r.evaluations = count.evaluations;
  r.seconds = since(t0);
  return r;
}

}  // namespace sbn
