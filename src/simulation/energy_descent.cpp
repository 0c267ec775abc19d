#include "simulation/energy_descent.h"

#include <lbfgs.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

#include "metrics/energy.h"
#include "simulation/chord_sum.h"

namespace sbn {
namespace {

struct Problem {
  size_t n;
  Soa unit, grad;
  double scale;  // 1 / N^2
  explicit Problem(size_t n_) : n(n_), unit(n_), grad(n_), scale(1.0 / (double(n_) * double(n_))) {}
};

// f(y) = 2 - (1/N^2) sum_ij |x_i - x_j| with x = y / |y|; df/dy = (I - x x^T) df/dx / |y|.
// The 2 keeps f positive (about 2/3), as liblbfgs's relative-decrease test needs.
lbfgsfloatval_t evaluate(void* instance, const lbfgsfloatval_t* y, lbfgsfloatval_t* g, const int,
                         const lbfgsfloatval_t) {
  auto& pr = *static_cast<Problem*>(instance);
  std::vector<double> len(pr.n);
  for (size_t i = 0; i < pr.n; ++i) {
    double a = y[3 * i], b = y[3 * i + 1], c = y[3 * i + 2];
    len[i] = std::sqrt(a * a + b * b + c * c);
    pr.unit.x[i] = a / len[i], pr.unit.y[i] = b / len[i], pr.unit.z[i] = c / len[i];
  }
  double sum = chord_sum_and_gradient(pr.unit, pr.grad);
  for (size_t i = 0; i < pr.n; ++i) {
    double gx = -pr.scale * pr.grad.x[i], gy = -pr.scale * pr.grad.y[i], gz = -pr.scale * pr.grad.z[i];
    double ux = pr.unit.x[i], uy = pr.unit.y[i], uz = pr.unit.z[i];
    double radial = gx * ux + gy * uy + gz * uz;
    g[3 * i] = (gx - radial * ux) / len[i];
    g[3 * i + 1] = (gy - radial * uy) / len[i];
    g[3 * i + 2] = (gz - radial * uz) / len[i];
  }
  return 2.0 - pr.scale * sum;
}

double since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

Points energy_gradient(const Points& points) {
  const size_t n = points.size();
  Soa p(n), g(n);
  for (size_t i = 0; i < n; ++i) {
    glm::dvec3 u = glm::normalize(points[i]);
    p.x[i] = u.x, p.y[i] = u.y, p.z[i] = u.z;
  }
  chord_sum_and_gradient(p, g);
  const double scale = 1.0 / (double(n) * double(n));
  Points out(n);
  for (size_t i = 0; i < n; ++i) {
    glm::dvec3 u(p.x[i], p.y[i], p.z[i]), gi = -scale * glm::dvec3(g.x[i], g.y[i], g.z[i]);
    out[i] = gi - glm::dot(gi, u) * u;
  }
  return out;
}

DescentResult descend_energy(const Points& start, const DescentSettings& s) {
  if (start.size() < 2) throw std::invalid_argument("descend_energy: needs at least 2 points");
  auto t0 = std::chrono::steady_clock::now();
  const size_t n = start.size();
  Problem pr(n);
  lbfgsfloatval_t* y = lbfgs_malloc(int(3 * n));
  if (!y) throw std::bad_alloc();
  for (size_t i = 0; i < n; ++i) {
    glm::dvec3 u = glm::normalize(start[i]);
    y[3 * i] = u.x, y[3 * i + 1] = u.y, y[3 * i + 2] = u.z;
  }
  lbfgs_parameter_t param;
  lbfgs_parameter_init(&param);
  param.m = int(s.memory);
  param.epsilon = 0;  // no gradient-norm stop: the energy-change rule below decides
  // liblbfgs stops when f fell by less than delta (relative) over `past` iterations. f is about
  // 2/3 and E^2 = f - 2/3, so a relative change r of E_N is a change 2 r E^2 of f.
  const double e0 = energy(start);
  param.past = 10;
  param.delta = std::max(1e-16, 2.0 * s.energy_stall * e0 * e0 / (2.0 / 3.0 + e0 * e0));
  param.max_iterations = int(s.max_iterations);
  struct Count {
    uint32_t evaluations = 0, iterations = 0;
    Problem* pr;
    const DescentSettings* settings;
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
    // f = 2 - sum / N^2 and E^2 = 4/3 - sum / N^2.
    if (c->settings->on_iteration)
      c->settings->on_iteration(uint32_t(k), std::sqrt(std::max(0.0, fx - 2.0 / 3.0)), since(c->t0));
    return 0;
  };
  lbfgsfloatval_t f = 0;
  int rc = lbfgs(int(3 * n), y, &f, eval, progress, &count, &param);

  DescentResult r;
  r.energy_before = e0;
  r.points.resize(n);
  for (size_t i = 0; i < n; ++i) r.points[i] = glm::normalize(glm::dvec3(y[3 * i], y[3 * i + 1], y[3 * i + 2]));
  lbfgs_free(y);
  if (rc == LBFGS_SUCCESS || rc == LBFGS_STOP || rc == LBFGS_ALREADY_MINIMIZED)
    r.stop = "converged";
  else if (rc == LBFGSERR_MAXIMUMITERATION)
    r.stop = "iteration-limit";
  else if (rc == LBFGSERR_ROUNDING_ERROR || rc == LBFGSERR_MAXIMUMLINESEARCH || rc == LBFGSERR_MINIMUMSTEP ||
           rc == LBFGSERR_MAXIMUMSTEP || rc == LBFGSERR_WIDTHTOOSMALL)
    r.stop = "precision-limit";  // the line search can no longer resolve a decrease in double
  else
    throw std::runtime_error("descend_energy: L-BFGS failed (liblbfgs code " + std::to_string(rc) + ")");
  // Never hand back a worse set than the one given (a failed line search restores its start
  // point, so this only guards the contract).
  r.energy_after = energy(r.points);
  if (!(r.energy_after <= r.energy_before)) {
    r.points.assign(start.begin(), start.end());
    for (auto& p : r.points) p = glm::normalize(p);
    r.energy_after = energy(r.points);
  }
  double g2 = 0;
  for (const auto& g : energy_gradient(r.points)) g2 += glm::dot(g, g);
  r.gradient_rms = std::sqrt(g2 / double(n));
  r.iterations = count.iterations;
  r.evaluations = count.evaluations;
  r.seconds = since(t0);
  return r;
}

}  // namespace sbn
