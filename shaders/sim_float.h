// The float32 functions of the simulation shaders that the native C++ transcriptions
// (bench/native_kernel.cpp, bench/native_agreement.cpp, tests/hard_cases) run too, written
// once. Valid C++ and GLSL like sim_interface.h: in C++ the GLSL built-ins and the vec3
// operations used here are defined below with GLSL's definitions (min(a, b) = b < a ? b : a,
// componentwise arithmetic, dot = x x' + y y' + z z' in that order, ...), so both languages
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
struct vec3 {
  float x, y, z;
};
inline vec3 operator+(vec3 a, vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline vec3 operator-(vec3 a, vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline vec3 operator*(vec3 a, float f) { return {a.x * f, a.y * f, a.z * f}; }
inline vec3 operator*(float f, vec3 a) { return {f * a.x, f * a.y, f * a.z}; }
inline vec3 operator/(vec3 a, float f) { return {a.x / f, a.y / f, a.z / f}; }
inline float dot(vec3 a, vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline vec3 cross(vec3 a, vec3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
inline float length(vec3 a) { return sqrt(dot(a, a)); }
#define SBN_SIM_INLINE inline
// GLSL's `precise` (no reassociation, no fusing) is C++'s default without -ffast-math.
#define SBN_PRECISE
#define SBN_INOUT(Type) Type&
#else
#define SBN_SIM_INLINE
#define SBN_PRECISE precise
#define SBN_INOUT(Type) inout Type
#endif

// Rotates x about axis d/|d| by phi = |d| (Rodrigues). sin and 1-cos come from their
// series (exact to 1e-9 for phi <= 0.25), so no device trig is involved.
SBN_SIM_INLINE vec3 rotate_by_axis(vec3 x, vec3 d, float phi) {
  if (phi <= 0.0f) return x;
  float phi2 = phi * phi;
  vec3 k = d / phi;
  float s = phi * (1.0f - phi2 / 6.0f * (1.0f - phi2 / 20.0f * (1.0f - phi2 / 42.0f)));
  float one_minus_c = phi2 / 2.0f * (1.0f - phi2 / 12.0f * (1.0f - phi2 / 30.0f));
  vec3 r = x * (1.0f - one_minus_c) + cross(k, x) * s + k * (dot(k, x) * one_minus_c);
  return r * inversesqrt(dot(r, r));
}

// Kahan summation: adds part to total, carrying the rounding error in comp. Every operation
// is `precise`, so the compiler can neither reassociate (s - total) - y to 0 nor fuse.
SBN_SIM_INLINE void kahan_add(SBN_PRECISE SBN_INOUT(vec3) total, SBN_PRECISE SBN_INOUT(vec3) comp, vec3 part) {
  SBN_PRECISE vec3 y = part - comp;
  SBN_PRECISE vec3 s = total + y;
  comp = (s - total) - y;
  total = s;
}

// |v| with no overflow or underflow in the squares: v scaled by its largest |component|
// first (0 for v = 0).
SBN_SIM_INLINE float safe_length(vec3 v) {
  float m = max(max(abs(v.x), abs(v.y)), abs(v.z));
  return m > 0.0f ? m * length(v / m) : 0.0f;
}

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
#undef SBN_PRECISE
#undef SBN_INOUT
#ifdef __cplusplus
}  // namespace sbn::sim_interface
#endif

#endif
