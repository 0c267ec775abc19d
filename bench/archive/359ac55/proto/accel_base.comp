#version 450
// Algorithm 1, steps 2 and 3: the angular acceleration at the new positions (all pairs),
// then the damped, clamped velocity update.
#extension GL_GOOGLE_include_directive : require
#include "sim_common.glsl"

layout(constant_id = 1) const uint LAW = 0u;      // 0 inverse square, 1 cosine (hemisphere), 2 cosine (all)
layout(constant_id = 2) const uint TARGETS = 4u;  // particles per invocation: they share each x_j load
// 0: 32-term blocks, Kahan outer sum (the default); 1: one running sum over j; 2: blocks,
// plain outer sum. 1 and 2 exist only to measure what 0 buys (docs/numerics.md).
layout(constant_id = 3) const uint SUMMATION = 0u;
const uint MAX_TARGETS = 8u;
const uint BLOCK = 32u;  // j terms summed per partial sum, before the compensated outer sum
// Floor of theta for the inverse-square law (kMinTheta in params.h): pairs closer than
// float32 resolves get a finite weight, so no term overflows.
const float MIN_THETA = 1e-6;

// theta = atan2(s, c) for s >= 0, without the device's atan2 (lavapipe's is off by up to
// ~350 ULP): reduce to [0, 1] and use the degree-17 odd polynomial of Abramowitz & Stegun
// 4.4.49 (|error| <= 2e-8).
float angle_between(float s, float c) {
  float ac = abs(c);
  float t = min(s, ac) / max(s, ac);
  float t2 = t * t;
  float p = t * (1.0 + t2 * (-0.3333314528 + t2 * (0.1999355085 + t2 * (-0.1420889944 + t2 * (0.1065626393 +
            t2 * (-0.0752896400 + t2 * (0.0429096138 + t2 * (-0.0161657367 + t2 * 0.0028662257))))))));
  float r = s > ac ? 1.5707963268 - p : p;
  return c < 0.0 ? 3.1415926536 - r : r;
}

// Weight over |x_j x x_i| for one pair; 0 where the cross product vanishes (self,
// coincident, antipodal: no defined axis). One sqrt and (inverse square) two divisions:
// on lavapipe inversesqrt is itself a sqrt and a division.
float weight_over_sin(float s2, float cosv) {
  float s = sqrt(s2);
  float w_over_s;
  if (LAW == 0u) {
    float theta = max(angle_between(s, cosv), MIN_THETA);
    w_over_s = 1.0 / (theta * theta * s);
  } else if (LAW == 1u) {
    w_over_s = max(cosv, 0.0) / s;
  } else {
    w_over_s = cosv / s;
  }
  return s2 > 0.0 ? w_over_s : 0.0;
}

void main() {
  if (converged()) return;
  uint first = gl_GlobalInvocationID.x * TARGETS;
  if (first >= pc.n) return;

  vec3 xi[MAX_TARGETS];
  precise vec3 total[MAX_TARGETS];
  precise vec3 comp[MAX_TARGETS];
  for (uint t = 0u; t < TARGETS; ++t) {
    xi[t] = pos[min(first + t, pc.n - 1u)].xyz;
    total[t] = vec3(0.0);
    comp[t] = vec3(0.0);
  }

  // SUMMATION 1: one block spanning all j, so part[] is the plain running sum.
  uint stride = SUMMATION == 1u ? pc.n : BLOCK;
  for (uint j0 = 0u; j0 < pc.n; j0 += stride) {
    vec3 part[MAX_TARGETS];
    for (uint t = 0u; t < TARGETS; ++t) part[t] = vec3(0.0);
    uint j1 = SUMMATION == 1u ? pc.n : min(j0 + BLOCK, pc.n);
    for (uint j = j0; j < j1; ++j) {
      vec3 xj = pos[j].xyz;
      for (uint t = 0u; t < TARGETS; ++t) {
        // (x_j - x_i) x x_i equals x_j x x_i, but the difference is exact for close pairs,
        // so the cross product keeps full relative precision where it is smallest.
        vec3 c = cross(xj - xi[t], xi[t]);
        part[t] += c * weight_over_sin(dot(c, c), dot(xi[t], xj));
      }
    }
    // Kahan: the outer sum over blocks keeps float32 accuracy at large N.
    for (uint t = 0u; t < TARGETS; ++t) {
      if (SUMMATION == 0u) {
        precise vec3 y = part[t] - comp[t];
        precise vec3 s = total[t] + y;
        comp[t] = (s - total[t]) - y;
        total[t] = s;
      } else {
        total[t] += part[t];
      }
    }
  }

  for (uint t = 0u; t < TARGETS; ++t) {
    uint i = first + t;
    if (i >= pc.n) break;
    // |a| capped at pc.accel_cap (direction kept): with it every product below and in
    // move.comp stays finite for any valid qs, dt and N. Below the cap this is qs2 * total.
    float len_total = length(total[t]);
    vec3 a_new = (len_total * pc.qs2 > pc.accel_cap ? pc.accel_cap / len_total : pc.qs2) * total[t];
    if (pc.mode == MODE_INITIAL) {
      acc[i] = vec4(a_new, 0.0);
      vel[i] = vec4(0.0);
      continue;
    }
    vec3 w = pc.damping * vel[i].xyz + (0.5 * pc.dt) * (acc[i].xyz + a_new);
    float len = length(w);
    float wmax = pc.max_step / pc.dt;
    if (len > wmax) w *= wmax / len;
    vel[i] = vec4(w, 0.0);
    acc[i] = vec4(a_new, 0.0);
  }
}
