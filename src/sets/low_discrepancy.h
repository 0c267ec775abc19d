#pragma once
// The paper's low-discrepancy peers (Hammersley, Sobol, Larcher-Pillichshammer): base-2
// digital nets on the unit square, lifted to the sphere by the area-preserving map.
#include <cstdint>

#include "sets/point_set.h"

namespace sbn {

// van der Corput base 2: the bits of i mirrored about the binary point (exact in double).
double radical_inverse2(uint32_t i);

// Second Sobol dimension (Joe-Kuo: polynomial x + 1, m_1 = 1, so m_k = 2 m_{k-1} xor m_{k-1},
// v_k = m_k / 2^k). Natural index order, not Gray code: the first 2^m points are the same set.
double sobol2(uint32_t i);

// Larcher-Pillichshammer radical inverse: generator matrix = all ones on and above the diagonal.
double lp_radical_inverse(uint32_t i);

// Area-preserving square-to-sphere map: z = 1 - 2u, phi = 2 pi v.
glm::dvec3 square_to_sphere(double u, double v);

// (i/N, radical_inverse2(i)), i = 0..N-1.
Points hammersley_points(uint32_t n);
// (radical_inverse2(i), sobol2(i)), the first N points of the 2D Sobol sequence.
Points sobol_points(uint32_t n);
// (i/N, lp_radical_inverse(i)), the Larcher-Pillichshammer (0,m,2)-net for N = 2^m.
Points lp_points(uint32_t n);

}  // namespace sbn
