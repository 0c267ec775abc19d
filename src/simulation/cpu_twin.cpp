#include "simulation/cpu_twin.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <utility>

namespace sbn {

std::vector<glm::dvec3> cpu_accelerations(const Points& x, Law law, double qs, double cap, double antipode) {
  const long n = long(x.size());
  std::vector<glm::dvec3> a(n);
  const double q2 = qs * qs;
  // Threads only where there is work for them: below that the fork costs more than the loop.
#pragma omp parallel for schedule(static) if (n >= 128)
  for (long i = 0; i < n; ++i) {
    glm::dvec3 sum(0.0);
    for (long j = 0; j < n; ++j) {
      glm::dvec3 c = glm::cross(x[j], x[i]);
      double s2 = glm::dot(c, c);
      if (!(s2 > kMinSin2)) continue;  // no usable axis (as in accel.comp)
      double s = std::sqrt(s2);
      double cosv = glm::dot(x[i], x[j]);
      double w = 0.0, sd = s;
      // One case per Law and no default: -Werror=switch (src/CMakeLists.txt) makes a missing one a
      // compile error.
      switch (law) {
        case Law::InverseSquare: {
          double theta = std::atan2(s, cosv);
          w = 1.0 / (theta * theta);
          if (antipode > 0.0) sd = std::max(s, -cosv * antipode);  // rounds the antipodal kink
          break;
        }
        case Law::Cosine: w = std::max(cosv, 0.0); break;
        case Law::CosineAll: w = cosv; break;
        case Law::Chord: w = 1.0, sd = glm::length(x[j] - x[i]); break;
      }
      sum += c * (w / sd);
    }
    // Same cap as the shader: |a| <= cap (acceleration_cap), direction kept.
    double t = glm::length(sum);
    a[i] = (t * q2 > cap ? cap / t : q2) * sum;
  }
  return a;
}

glm::dvec3 rotate_by_axis(const glm::dvec3& x, const glm::dvec3& d) {
  double phi2 = glm::dot(d, d);
  if (!(phi2 > 0.0)) return x;
  double phi = std::sqrt(phi2);
  glm::dvec3 k = d / phi;
  // |phi| <= kMaxStep (0.25): the truncation error of these series is below 1e-9.
  double s = phi * (1.0 - phi2 / 6.0 * (1.0 - phi2 / 20.0 * (1.0 - phi2 / 42.0)));
  double one_minus_c = phi2 / 2.0 * (1.0 - phi2 / 12.0 * (1.0 - phi2 / 30.0));
  glm::dvec3 r = x * (1.0 - one_minus_c) + glm::cross(k, x) * s + k * (glm::dot(k, x) * one_minus_c);
  return r / std::sqrt(glm::dot(r, r));
}

CpuSimulation::CpuSimulation(const SimParams& params, const Points& start) : CpuSimulation(set_up_run(params, start)) {}

CpuSimulation::CpuSimulation(RunSetup setup)
    : p_(setup.params),
      qs_(setup.qs),
      antipode_(setup.antipode),
      start_report_(setup.report),
      x_(std::move(setup.start)),
      w_(x_.size(), glm::dvec3(0.0)),
      a_(cpu_accelerations(x_, p_.law, qs_, acceleration_cap(p_), antipode_)),
      last_max_step_(std::numeric_limits<double>::infinity()) {}

RunResult CpuSimulation::run(uint32_t iterations) {
  auto t0 = std::chrono::steady_clock::now();
  RunResult r;
  const double dt = p_.dt, vmax = p_.max_step / p_.dt;
  for (uint32_t it = 0; it < iterations; ++it) {
    if (last_max_step_ < p_.tolerance) {
      r.reason = StopReason::Converged;
      break;
    }
    double max_step = 0.0;
    for (size_t i = 0; i < x_.size(); ++i) {
      glm::dvec3 d = w_[i] * dt + a_[i] * (0.5 * dt * dt);
      double len = std::sqrt(glm::dot(d, d));
      if (len > p_.max_step) {
        d *= p_.max_step / len;
        len = p_.max_step;
      }
      x_[i] = rotate_by_axis(x_[i], d);
      max_step = std::max(max_step, len);
    }
    auto a_new = cpu_accelerations(x_, p_.law, qs_, acceleration_cap(p_), antipode_);
    for (size_t i = 0; i < x_.size(); ++i) {
      glm::dvec3 w = p_.damping * w_[i] + 0.5 * (a_[i] + a_new[i]) * dt;
      double len = std::sqrt(glm::dot(w, w));
      if (len > vmax) w *= vmax / len;
      w_[i] = w;
    }
    a_ = std::move(a_new);
    last_max_step_ = max_step;
    ++r.iterations;
  }
  if (last_max_step_ < p_.tolerance) r.reason = StopReason::Converged;
  r.last_max_step = last_max_step_;
  r.device_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace sbn
