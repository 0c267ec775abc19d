#pragma once
// Quadrature quality: equal-weight estimates (4 pi / N) sum f(R x_i) of integrands whose
// integrals over S^2 are known, averaged over random rotations R.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <glm/mat3x3.hpp>

#include "sets/point_set.h"

namespace sbn {

struct Integrand {
  std::string name;
  double exact;  // integral over the unit sphere
  std::function<double(const glm::dvec3&)> f;
};

// The fixed test set, in this order:
//   polynomial  1 + x + y^2 + x^2 y + x^4 + y^5 + x^2 y^2 z^2   216 pi / 35 (monomial moments)
//   tanh_step   1 + tanh(-9 (x + y - z))                       4 pi (tanh odd, x -> -x symmetric)
//   cap_step    1 if z > 0 else 0                               2 pi (a hemisphere)
//   tanh_cap    1 + tanh(9 (z - 1/2))        2 pi (2 + (ln cosh 4.5 - ln cosh 13.5) / 9)
//   cap_60      1 if z > 1/2 else 0                             pi (cap of polar angle 60 deg)
// (z-only functions: the integral is 2 pi times the integral over z in [-1, 1], Archimedes.
// An antipodally symmetric set integrates tanh_step and cap_step exactly, hence the last two.)
//   ylm_1, ylm_2, ylm_4, ylm_8: zonal harmonics Y_l0 = sqrt((2l+1)/(4 pi)) P_l(z)   0
// Rotating the points turns the zonal harmonics into arbitrary degree-l harmonics.
const std::vector<Integrand>& test_integrands();

// (4 pi / N) sum_i f(R x_i).
double integrate(const Points& points, const Integrand& integrand, const glm::dmat3& rotation);

struct IntegrationError {
  std::string name;
  double exact;
  double mean_abs;  // mean |estimate - exact| over the rotations
  double rms;
  double max_abs;
};

// For every test integrand, errors over `rotations` Haar-random rotations drawn from Rng(seed)
// (the same rotations for every integrand and every set with that seed).
std::vector<IntegrationError> integration_errors(const Points& points, uint32_t rotations, uint64_t seed);

}  // namespace sbn
