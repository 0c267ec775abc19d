#include "simulation/fast_energy_descent.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>

#include "metrics/energy.h"
#include "simulation/sphere_lbfgs.h"

namespace sbn {
namespace {

double since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

Soa to_soa(const Points& p) {
  Soa s(p.size());
  for (size_t i = 0; i < p.size(); ++i) {
    glm::dvec3 u = glm::normalize(p[i]);
    s.x[i] = u.x, s.y[i] = u.y, s.z[i] = u.z;
  }
  return s;
}

// The rms over points of the gradient's part tangent to the sphere.
double tangential_rms(const Soa& unit, const Soa& g) {
  const size_t n = unit.x.size();
  double g2 = 0;
  for (size_t i = 0; i < n; ++i) {
    glm::dvec3 u(unit.x[i], unit.y[i], unit.z[i]), gi(g.x[i], g.y[i], g.z[i]);
    glm::dvec3 t = gi - glm::dot(gi, u) * u;
    g2 += glm::dot(t, t);
  }
  return std::sqrt(g2 / double(n));
}

}  // namespace

double energy_fast(const Points& points, const FastChordSettings& settings) {
  Soa unit = to_soa(points), g(points.size());
  double sum = FastChordSum(unit, settings).sum_and_gradient(unit, g);
  const double n = double(points.size());
  return std::sqrt(std::max(0.0, 4.0 / 3.0 - sum / (n * n)));
}

FastDescentResult descend_energy_fast(const Points& start, const FastDescentSettings& s) {
  if (start.size() < 2) throw std::invalid_argument("descend_energy_fast: needs at least 2 points");
  if (!(s.rebuild_spacings > 0)) throw std::invalid_argument("descend_energy_fast: rebuild_spacings must be > 0");
  auto t0 = std::chrono::steady_clock::now();
  const size_t n = start.size();
  const double scale = 1.0 / (double(n) * double(n));
  const double limit = s.rebuild_spacings * std::sqrt(4 * std::numbers::pi / double(n));
  FastDescentResult r;
  Points points(start);
  for (auto& p : points) p = glm::normalize(p);
  double e0 = 0;
  uint32_t iterations = 0;
  while (true) {
    Soa built = to_soa(points);
    FastChordSum sum(built, s.sum);
    ++r.builds;
    bool moved = false;
    // f = 2 - S / N^2 as in descend_energy; the objective also notes when a point has gone
    // `limit` from where the structure was built. Far outside its cell the interpolation is
    // a polynomial extrapolated, unbounded below: line-search trials that move a point more
    // than 2 limit get a value far above any set's (f < 2), so the search steps back.
    SphereObjective f = [&](const Soa& unit, Soa& grad) {
      double total = sum.sum_and_gradient(unit, grad);
      double worst = 0;
      for (size_t i = 0; i < n; ++i) {
        grad.x[i] *= -scale, grad.y[i] *= -scale, grad.z[i] *= -scale;
        double dx = unit.x[i] - built.x[i], dy = unit.y[i] - built.y[i], dz = unit.z[i] - built.z[i];
        worst = std::max(worst, dx * dx + dy * dy + dz * dz);
      }
      if (worst > limit * limit) moved = true;
      if (worst > 4 * limit * limit) return 10.0;
      return 2.0 - scale * total;
    };
    if (r.builds == 1) {
      Soa g(n);
      e0 = std::sqrt(std::max(0.0, f(built, g) - 2.0 / 3.0));
      moved = false;
      r.energy_before = e0;
    }
    SphereLbfgsSettings ls;
    ls.memory = s.descent.memory;
    ls.max_iterations = s.descent.max_iterations - iterations;
    ls.past = 10;
    ls.delta = std::max(1e-16, 2.0 * s.descent.energy_stall * e0 * e0 / (2.0 / 3.0 + e0 * e0));
    ls.interrupt = [&] { return moved; };
    const uint32_t done = iterations;
    if (s.descent.on_iteration)
      ls.on_iteration = [&](uint32_t k, double fx, double sec) {
        s.descent.on_iteration(done + k, std::sqrt(std::max(0.0, fx - 2.0 / 3.0)), since(t0));
        (void)sec;
      };
    SphereLbfgsResult run = minimize_on_sphere(points, f, ls, "descend_energy_fast");
    points = std::move(run.points);
    iterations += run.iterations;
    r.evaluations += run.evaluations;
    r.stop = run.stop;
    if (run.stop != "interrupted" || iterations >= s.descent.max_iterations) {
      if (run.stop == "interrupted") r.stop = "iteration-limit";
      // The approximate energy and gradient at the end, from the last structure.
      Soa unit = to_soa(points), g(n);
      double fx = f(unit, g);
      r.approx_energy_after = std::sqrt(std::max(0.0, fx - 2.0 / 3.0));
      r.gradient_rms = tangential_rms(unit, g);
      break;
    }
  }
  if (s.exact_check) {
    auto tc = std::chrono::steady_clock::now();
    r.energy_after = energy(points);
    r.exact_check_seconds = since(tc);
  } else {
    r.energy_after = r.approx_energy_after;
  }
  r.points = std::move(points);
  r.iterations = iterations;
  r.seconds = since(t0);
  return r;
}

}  // namespace sbn
