#include "simulation/sphere_lbfgs.h"

#include <lbfgs.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <new>
#include <stdexcept>
#include <vector>

namespace sbn {
namespace {

struct Run {
  const SphereObjective& objective;
  const SphereLbfgsSettings& settings;
  Soa unit, grad;
  std::vector<double> len;
  uint32_t evaluations = 0, iterations = 0;
  bool interrupted = false;
  std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
  Run(const SphereObjective& f, const SphereLbfgsSettings& s, size_t n)
      : objective(f), settings(s), unit(n), grad(n), len(n) {}
};

// dF/dy = (I - x x^T) dF/dx / |y|.
lbfgsfloatval_t evaluate(void* instance, const lbfgsfloatval_t* y, lbfgsfloatval_t* g, const int,
                         const lbfgsfloatval_t) {
  auto& r = *static_cast<Run*>(instance);
  ++r.evaluations;
  const size_t n = r.len.size();
  for (size_t i = 0; i < n; ++i) {
    double a = y[3 * i], b = y[3 * i + 1], c = y[3 * i + 2];
    r.len[i] = std::sqrt(a * a + b * b + c * c);
    r.unit.x[i] = a / r.len[i], r.unit.y[i] = b / r.len[i], r.unit.z[i] = c / r.len[i];
  }
  double f = r.objective(r.unit, r.grad);
  for (size_t i = 0; i < n; ++i) {
    if (i < r.settings.frozen) {
      g[3 * i] = g[3 * i + 1] = g[3 * i + 2] = 0;
      continue;
    }
    double gx = r.grad.x[i], gy = r.grad.y[i], gz = r.grad.z[i];
    double ux = r.unit.x[i], uy = r.unit.y[i], uz = r.unit.z[i];
    double radial = gx * ux + gy * uy + gz * uz;
    g[3 * i] = (gx - radial * ux) / r.len[i];
    g[3 * i + 1] = (gy - radial * uy) / r.len[i];
    g[3 * i + 2] = (gz - radial * uz) / r.len[i];
  }
  return f;
}

int progress(void* instance, const lbfgsfloatval_t*, const lbfgsfloatval_t*, const lbfgsfloatval_t fx,
             const lbfgsfloatval_t, const lbfgsfloatval_t, const lbfgsfloatval_t, int, int k, int) {
  auto& r = *static_cast<Run*>(instance);
  r.iterations = uint32_t(k);
  if (r.settings.on_iteration)
    r.settings.on_iteration(uint32_t(k), fx,
                            std::chrono::duration<double>(std::chrono::steady_clock::now() - r.t0).count());
  if (r.settings.interrupt && r.settings.interrupt()) {
    r.interrupted = true;
    return 1;
  }
  return 0;
}

}  // namespace

SphereLbfgsResult minimize_on_sphere(const Points& start, const SphereObjective& objective,
                                     const SphereLbfgsSettings& s, const std::string& who) {
  const size_t n = start.size();
  std::unique_ptr<lbfgsfloatval_t, void (*)(lbfgsfloatval_t*)> y(lbfgs_malloc(int(3 * n)), lbfgs_free);
  if (!y) throw std::bad_alloc();
  for (size_t i = 0; i < n; ++i) {
    glm::dvec3 u = glm::normalize(start[i]);
    y.get()[3 * i] = u.x, y.get()[3 * i + 1] = u.y, y.get()[3 * i + 2] = u.z;
  }
  lbfgs_parameter_t param;
  lbfgs_parameter_init(&param);
  param.m = int(s.memory);
  param.epsilon = 0;  // no gradient-norm stop: the relative-decrease rule decides
  param.past = s.past;
  param.delta = s.delta;
  param.max_iterations = int(s.max_iterations);
  Run run(objective, s, n);
  lbfgsfloatval_t f = 0;
  int rc = lbfgs(int(3 * n), y.get(), &f, evaluate, progress, &run, &param);

  SphereLbfgsResult r;
  r.points.resize(n);
  const lbfgsfloatval_t* v = y.get();
  for (size_t i = 0; i < n; ++i) r.points[i] = glm::normalize(glm::dvec3(v[3 * i], v[3 * i + 1], v[3 * i + 2]));
  if (run.interrupted)
    r.stop = "interrupted";
  else if (rc == LBFGS_SUCCESS || rc == LBFGS_STOP || rc == LBFGS_ALREADY_MINIMIZED)
    r.stop = "converged";
  else if (rc == LBFGSERR_MAXIMUMITERATION)
    r.stop = "iteration-limit";
  else if (rc == LBFGSERR_ROUNDING_ERROR || rc == LBFGSERR_MAXIMUMLINESEARCH || rc == LBFGSERR_MINIMUMSTEP ||
           rc == LBFGSERR_MAXIMUMSTEP || rc == LBFGSERR_WIDTHTOOSMALL)
    r.stop = "precision-limit";  // the line search can no longer resolve a decrease in double
  else
    throw std::runtime_error(who + ": L-BFGS failed (liblbfgs code " + std::to_string(rc) + ")");
  r.iterations = run.iterations;
  r.evaluations = run.evaluations;
  return r;
}

}  // namespace sbn
