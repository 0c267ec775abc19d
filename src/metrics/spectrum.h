#pragma once
// Angular power spectrum: the blue-noise view in frequency (spherical harmonic degree l).
#include <cstdint>
#include <vector>

#include "metrics/legendre.h"
#include "sets/point_set.h"

namespace sbn {

// P(l) = (1/N) sum_i sum_j P_l(x_i . x_j), l = 0..lmax (diagonal included, so P(0) = N and
// i.i.d. random points have E[P(l)] = 1 for l >= 1; blue noise is ~0 at low l). Equals
// (4 pi / (2l+1)) / N * sum_m |sum_i Y_lm(x_i)|^2 by the addition theorem. Exact all-pairs
// O(N^2 lmax), OpenMP; rows are summed in fixed chunks, so results do not depend on threads.
std::vector<double> angular_power_spectrum(const Points& points, uint32_t lmax);

}  // namespace sbn
