// The float32 functions of the simulation shaders that the native C++ transcriptions
// (bench/native_kernel.cpp, bench/native_agreement.cpp, tests/hard_cases) run too, written
// once. Valid C++ and GLSL like sim_interface.h: in C++ the GLSL built-ins used here are
// defined below with GLSL's definitions (min(a, b) = b < a ? b : a, ...), so both languages
// compute the same operations in the same order. The project builds with -ffp-contract=off
// and lavapipe does not fuse either, so the results agree to the bit.
#ifndef SBN_SIM_FLOAT_H
#define SBN_SIM_FLOAT_H

#include "sim_interface.h"

#ifdef __cplusplus
#include <bit>
namespace sbn::sim_interface {
inline float abs(float a) { return __builtin_fabsf(a); }
inline float min(float a, float b) { return b < a ? b : a; }
inline float max(float a, float b) { return a < b ? b : a; }
inline float sqrt(float a) { return __builtin_sqrtf(a); }
inline float inversesqrt(float a) { return 1.0f / sqrt(a); }  // lavapipe's: exactly 1 / sqrt
inline float uintBitsToFloat(uint u) { return std::bit_cast<float>(u); }
#define SBN_SIM_INLINE inline
#else
#define SBN_SIM_INLINE
#endif

// theta = atan2(s, c) for s >= 0, without the device's atan2 (lavapipe's is off by up to
// ~350 ULP): reduce to [0, 1] and use the degree-17 odd polynomial of Abramowitz & Stegun
// 4.4.49 (|error| <= 2e-8).
SBN_SIM_INLINE float angle_between(float s, float c) {
  float ac = abs(c);
  float t = min(s, ac) / max(s, ac);
  float t2 = t * t;
  float p = t * (1.0f + t2 * (-0.3333314528f + t2 * (0.1999355085f + t2 * (-0.1420889944f + t2 * (0.1065626393f +
            t2 * (-0.0752896400f + t2 * (0.0429096138f + t2 * (-0.0161657367f + t2 * 0.0028662257f))))))));
  float r = s > ac ? 1.5707963268f - p : p;
  return c < 0.0f ? 3.1415926536f - r : r;
}

// Weight over |x_j x x_i| of one pair under force law `law` (LAW_*): s2 = |c|^2 with
// c = (x_j - x_i) x x_i, cosv = x_i . x_j, chord2 = |x_j - x_i|^2 (read by the chord law
// only). 0 where the cross product (almost) vanishes (self, coincident, antipodal: no defined
// axis). One sqrt and (inverse square) two divisions: on lavapipe inversesqrt is itself a
// sqrt and a division. `round_antipode` is SPEC_ROUND_ANTIPODE, `antipode` pc.antipode.
// Every LAW_* has its branch and there is no catch-all: an id without one gives NaN, which
// the twin agreement test and sbn-speed's agreement run report.
SBN_SIM_INLINE float law_weight_over_sin(uint law, bool round_antipode, float s2, float cosv, float chord2,
                                         float antipode) {
  float s = sqrt(s2);
  float w_over_s = uintBitsToFloat(0x7fc00000u);
  if (law == LAW_INVERSE_SQUARE) {
    float theta = angle_between(s, cosv);
    // Near the antipode the axis flips while 1/theta^2 stays 1/pi^2: the potential has a
    // kink there. Dividing by max(s, -cos * radius) instead of s scales the weight by
    // s / radius within the radius of the antipode, and changes nothing elsewhere.
    float s_far = round_antipode ? max(s, -cosv * antipode) : s;
    w_over_s = 1.0f / (theta * theta * s_far);
  } else if (law == LAW_COSINE) {
    w_over_s = max(cosv, 0.0f) / s;
  } else if (law == LAW_COSINE_ALL) {
    w_over_s = cosv / s;
  } else if (law == LAW_CHORD) {
    // eq. 4's pair term |x_i - x_j| pushes x_i along (x_i - x_j) / |x_i - x_j|, whose axis is
    // c / |x_j - x_i|. The chord comes from the exact difference, not from 2 - 2 cos.
    w_over_s = inversesqrt(chord2);
  }
  return s2 > MIN_S2 ? w_over_s : 0.0f;
}

#undef SBN_SIM_INLINE
#ifdef __cplusplus
}  // namespace sbn::sim_interface
#endif

#endif
