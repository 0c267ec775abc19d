#pragma once
// Helpers shared by the hard-case tests and the heavy probe: known optima, pair-dot
// comparison, force error, and float32 models of the shader's angle arithmetic.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "sets/point_set.h"
#include "shaders/sim_float.h"
#include "support/force_error.h"

namespace sbn::hard {

// Sorted pair dot products x_i . x_j (i < j) of the known minimiser of sum 1/theta for
// N = 2, 3, 4, 5 (triangular bipyramid), 6, 12; empty for other N.
inline std::vector<double> ideal_pair_dots(uint32_t n) {
  std::vector<double> d;
  auto add = [&](double v, int k) { d.insert(d.end(), k, v); };
  const double r5 = 1.0 / std::sqrt(5.0);
  switch (n) {
    case 2: add(-1.0, 1); break;
    case 3: add(-0.5, 3); break;
    case 4: add(-1.0 / 3.0, 6); break;
    case 5: add(-1.0, 1), add(-0.5, 3), add(0.0, 6); break;
    case 6: add(-1.0, 3), add(0.0, 12); break;
    case 12: add(-1.0, 6), add(-r5, 30), add(r5, 30); break;
    default: break;
  }
  std::sort(d.begin(), d.end());
  return d;
}

inline std::vector<double> pair_dots(const Points& x) {
  std::vector<double> d;
  for (size_t i = 0; i < x.size(); ++i)
    for (size_t j = i + 1; j < x.size(); ++j) d.push_back(glm::dot(glm::normalize(x[i]), glm::normalize(x[j])));
  std::sort(d.begin(), d.end());
  return d;
}

// Largest |sorted pair dot - ideal sorted pair dot|; +inf if no ideal is known.
inline double dot_error(const Points& x) {
  std::vector<double> ideal = ideal_pair_dots(uint32_t(x.size())), got = pair_dots(x);
  if (ideal.empty() || ideal.size() != got.size()) return INFINITY;
  double worst = 0.0;
  for (size_t k = 0; k < got.size(); ++k) worst = std::max(worst, std::abs(got[k] - ideal[k]));
  return worst;
}

// sum over pairs of 1/theta: what the inverse-square law minimises.
inline double inverse_theta_energy(const Points& x) {
  double u = 0.0;
  for (size_t i = 0; i < x.size(); ++i)
    for (size_t j = i + 1; j < x.size(); ++j) {
      glm::dvec3 a = glm::normalize(x[i]), b = glm::normalize(x[j]);
      u += 1.0 / std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
    }
  return u;
}

// relative_force_error: support/force_error.h.
using test::relative_force_error;

inline bool all_finite_unit(const Points& x, double tol, double* worst_out = nullptr) {
  double worst = 0.0;
  bool finite = true;
  for (const auto& p : x) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) finite = false;
    worst = std::max(worst, std::abs(glm::length(p) - 1.0));
  }
  if (worst_out) *worst_out = worst;
  return finite && worst < tol;
}

// ---- float32 models of the angle (test 4) ----
// The shader's angle_between (Abramowitz & Stegun 4.4.49): shaders/sim_float.h itself.
inline float shader_atan2(float s, float c) { return sim_interface::angle_between(s, c); }

struct AngleErrors {
  double reference;    // angle between the two float32 vectors, in double
  double acos_dot;     // float32 acos(dot)
  double atan2_plain;  // float32 atan2(|x_j x x_i|, dot), cross of the vectors themselves
  double atan2_exact;  // float32 atan2(|(x_j - x_i) x x_i|, dot): what accel.comp does
};

// Angles of the pair (a, b), both already float32.
inline AngleErrors angles(const glm::vec3& a, const glm::vec3& b) {
  AngleErrors e;
  glm::dvec3 ad(a), bd(b);
  ad /= std::sqrt(glm::dot(ad, ad));
  bd /= std::sqrt(glm::dot(bd, bd));
  glm::dvec3 cd = glm::cross(bd - ad, ad);
  e.reference = std::atan2(std::sqrt(glm::dot(cd, cd)), glm::dot(ad, bd));
  float dot = glm::dot(a, b);
  e.acos_dot = std::acos(std::min(1.0f, std::max(-1.0f, dot)));
  glm::vec3 cp = glm::cross(b, a);
  e.atan2_plain = shader_atan2(std::sqrt(glm::dot(cp, cp)), dot);
  glm::vec3 ce = glm::cross(b - a, a);
  e.atan2_exact = shader_atan2(std::sqrt(glm::dot(ce, ce)), dot);
  return e;
}

}  // namespace sbn::hard
