#pragma once
// Starting sets for the simulation: i.i.d. uniform random and spherical Fibonacci.
#include <cstdint>

#include "sets/point_set.h"

namespace sbn {

// Uniform on the sphere by rejection from the cube, then normalisation: uses only + * / sqrt,
// so the same seed gives the same bits on every IEEE platform.
Points random_points(uint32_t n, uint64_t seed);

// Spherical Fibonacci (Marques et al. 2013): z_i = 1 - (2i+1)/N, phi_i = 2*pi*frac(i/golden).
Points fibonacci_points(uint32_t n);

}  // namespace sbn
