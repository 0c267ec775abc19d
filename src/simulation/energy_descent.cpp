#include "simulation/energy_descent.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

#include "metrics/energy.h"
#include "simulation/chord_sum.h"
#include "simulation/sphere_lbfgs.h"

namespace sbn {
namespace {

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
  // f = 2 - (1/N^2) sum_ij |x_i - x_j|; the 2 keeps f positive (about 2/3), as liblbfgs's
  // relative-decrease test needs.
  const double scale = 1.0 / (double(n) * double(n));
  SphereObjective f = [scale](const Soa& unit, Soa& grad) {
    double sum = chord_sum_and_gradient(unit, grad);
    for (size_t i = 0; i < grad.x.size(); ++i)
      grad.x[i] = -scale * grad.x[i], grad.y[i] = -scale * grad.y[i], grad.z[i] = -scale * grad.z[i];
    return 2.0 - scale * sum;
  };
  SphereLbfgsSettings ls;
  ls.memory = s.memory;
  ls.max_iterations = s.max_iterations;
  // liblbfgs stops when f fell by less than delta (relative) over `past` iterations. f is about
  // 2/3 and E^2 = f - 2/3, so a relative change r of E_N is a change 2 r E^2 of f.
  const double e0 = energy(start);
  ls.past = 10;
  ls.delta = std::max(1e-16, 2.0 * s.energy_stall * e0 * e0 / (2.0 / 3.0 + e0 * e0));
  if (s.on_iteration)  // f = 2 - sum / N^2 and E^2 = 4/3 - sum / N^2
    ls.on_iteration = [&](uint32_t k, double fx, double sec) {
      s.on_iteration(k, std::sqrt(std::max(0.0, fx - 2.0 / 3.0)), sec);
    };
  SphereLbfgsResult run = minimize_on_sphere(start, f, ls, "descend_energy");

  DescentResult r;
  r.energy_before = e0;
  r.points = std::move(run.points);
  r.stop = run.stop;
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
  r.iterations = run.iterations;
  r.evaluations = run.evaluations;
  r.seconds = since(t0);
  return r;
}

}  // namespace sbn
