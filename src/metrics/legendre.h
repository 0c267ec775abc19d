#pragma once
// Legendre polynomials, shared by the power spectrum and the zonal-harmonic integrands.
#include <cstdint>

namespace sbn {

// P_l(t) by the three-term recurrence (l+1) P_{l+1} = (2l+1) t P_l - l P_{l-1}, stable for |t| <= 1.
inline double legendre(uint32_t l, double t) {
  double p0 = 1.0, p1 = t;
  if (l == 0) return p0;
  for (uint32_t k = 1; k < l; ++k) {
    double p2 = ((2.0 * k + 1.0) * t * p1 - k * p0) / (k + 1.0);
    p0 = p1, p1 = p2;
  }
  return p1;
}

}  // namespace sbn
