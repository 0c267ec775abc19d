#include "simulation/energy_descent.h"

#include <lbfgs.h>

#include <chrono>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

#include "metrics/energy.h"

namespace sbn {
namespace {

// Coordinates as separate arrays so the inner loop vectorises.
struct Soa {
  std::vector<double> x, y, z;
  explicit Soa(size_t n) : x(n), y(n), z(n) {}
};

// sum_ij |x_i - x_j| (ordered pairs) and its gradient d/dx_i = 2 sum_j (x_i - x_j) / |x_i - x_j|.
// Each unordered pair is visited once: the rows are cut into at most 32 fixed blocks, every
// block pair (I <= J) is one task with its own partial sums, and the partials are added in
// a fixed order, so the result does not depend on the thread count or schedule.
double chord_sum_and_gradient(const Soa& p, Soa& grad) {
  const long n = long(p.x.size());
  const long block = std::max(128L, (n + 31) / 32);
  const long nb = (n + block - 1) / block;
  std::vector<std::pair<long, long>> tasks;
  for (long bi = 0; bi < nb; ++bi)
    for (long bj = bi; bj < nb; ++bj) tasks.push_back({bi, bj});
  const long nt = long(tasks.size());
  // Per task: the pair sum, and gradient partials for block I then block J (xyz interleaved).
  std::vector<double> sums(nt), parts(size_t(nt) * 6 * block, 0.0);
  // Threads only where a task is worth a fork: on a loaded machine a parallel region per
  // evaluation of a small set costs more than the pairs (300x measured at N = 150).
#pragma omp parallel for schedule(dynamic, 1) if (n >= 1024)
  for (long t = 0; t < nt; ++t) {
    const long i0 = tasks[t].first * block, i1 = std::min(n, i0 + block);
    const long j0 = tasks[t].second * block, j1 = std::min(n, j0 + block);
    double* gi = &parts[size_t(t) * 6 * block];
    double* gj = gi + 3 * block;
    std::vector<double> gjx(block, 0.0), gjy(block, 0.0), gjz(block, 0.0);
    double s = 0;
    for (long i = i0; i < i1; ++i) {
      const double xi = p.x[i], yi = p.y[i], zi = p.z[i];
      const long js = tasks[t].first == tasks[t].second ? i + 1 : j0;
      double si = 0, gx = 0, gy = 0, gz = 0;
#pragma omp simd reduction(+ : si, gx, gy, gz)
      for (long j = js; j < j1; ++j) {
        double dx = xi - p.x[j], dy = yi - p.y[j], dz = zi - p.z[j];
        double r = std::sqrt(dx * dx + dy * dy + dz * dz);
        double inv = r > 0 ? 1.0 / r : 0.0;
        si += r;
        gx += dx * inv, gy += dy * inv, gz += dz * inv;
        gjx[j - j0] -= dx * inv, gjy[j - j0] -= dy * inv, gjz[j - j0] -= dz * inv;
      }
      s += si;
      gi[3 * (i - i0)] = gx, gi[3 * (i - i0) + 1] = gy, gi[3 * (i - i0) + 2] = gz;
    }
    for (long j = 0; j < j1 - j0; ++j) gj[3 * j] = gjx[j], gj[3 * j + 1] = gjy[j], gj[3 * j + 2] = gjz[j];
    sums[t] = s;
  }
  std::fill(grad.x.begin(), grad.x.end(), 0.0);
  std::fill(grad.y.begin(), grad.y.end(), 0.0);
  std::fill(grad.z.begin(), grad.z.end(), 0.0);
  double sum = 0, comp = 0;
  for (long t = 0; t < nt; ++t) {
    for (int side = 0; side < 2; ++side) {
      const long r0 = (side == 0 ? tasks[t].first : tasks[t].second) * block, r1 = std::min(n, r0 + block);
      const double* g = &parts[size_t(t) * 6 * block + size_t(side) * 3 * block];
      for (long r = r0; r < r1; ++r)
        grad.x[r] += 2 * g[3 * (r - r0)], grad.y[r] += 2 * g[3 * (r - r0) + 1], grad.z[r] += 2 * g[3 * (r - r0) + 2];
    }
    double y = 2 * sums[t] - comp, u = sum + y;  // 2: both orders of each pair
    comp = (u - sum) - y;
    sum = u;
  }
  return sum;
}

struct Problem {
  size_t n;
  Soa unit, grad;
  double scale;  // 1 / N^2
  explicit Problem(size_t n_) : n(n_), unit(n_), grad(n_), scale(1.0 / (double(n_) * double(n_))) {}
};

// f(y) = 2 - (1/N^2) sum_ij |x_i - x_j| with x = y / |y|; df/dy = (I - x x^T) df/dx / |y|.
// The 2 keeps f positive (about 2/3), as liblbfgs's relative-decrease test needs.
lbfgsfloatval_t evaluate(void* instance, const lbfgsfloatval_t* y, lbfgsfloatval_t* g, const int, const lbfgsfloatval_t) {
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
    if (c->settings->on_iteration) c->settings->on_iteration(uint32_t(k), std::sqrt(std::max(0.0, fx - 2.0 / 3.0)), since(c->t0));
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
