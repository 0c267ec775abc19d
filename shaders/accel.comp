#version 450
// Algorithm 1, steps 2 and 3: the angular acceleration at the new positions (all pairs),
// then the damped, clamped velocity update.
#extension GL_GOOGLE_include_directive : require
#include "sim_common.glsl"

// LAW_*: inverse square, cosine (hemisphere), cosine (all), chord (the gradient of eq. 4)
layout(constant_id = SPEC_LAW) const uint LAW = LAW_INVERSE_SQUARE;
layout(constant_id = SPEC_TARGETS) const uint TARGETS = 4u;  // particles per invocation: they share each x_j load
// SUMMATION_BLOCKED_KAHAN: BLOCK-term blocks, Kahan outer sum (the default); SUMMATION_PLAIN:
// one running sum over j; SUMMATION_BLOCKED: blocks, plain outer sum. The last two exist only
// to measure what the first buys (docs/numerics.md).
layout(constant_id = SPEC_SUMMATION) const uint SUMMATION = SUMMATION_BLOCKED_KAHAN;
// 1: round off the kink of the inverse-square potential at the antipode over pc.antipode
// (set only for N < 16, where the optima hold antipodal pairs; docs/numerics.md).
layout(constant_id = SPEC_ROUND_ANTIPODE) const uint ROUND_ANTIPODE = 0u;
// MAX_TARGETS, BLOCK and MIN_S2: sim_interface.h.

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

// Weight over |x_j x x_i| for one pair; 0 where the cross product (almost) vanishes (self,
// coincident, antipodal: no defined axis). One sqrt and (inverse square) two divisions:
// on lavapipe inversesqrt is itself a sqrt and a division.
float weight_over_sin(float s2, float cosv, float chord2) {
  float s = sqrt(s2);
  float w_over_s;
  if (LAW == LAW_INVERSE_SQUARE) {
    float theta = angle_between(s, cosv);
    // Near the antipode the axis flips while 1/theta^2 stays 1/pi^2: the potential has a
    // kink there. Dividing by max(s, -cos * radius) instead of s scales the weight by
    // s / radius within the radius of the antipode, and changes nothing elsewhere.
    float s_far = ROUND_ANTIPODE != 0u ? max(s, -cosv * pc.antipode) : s;
    w_over_s = 1.0 / (theta * theta * s_far);
  } else if (LAW == LAW_COSINE) {
    w_over_s = max(cosv, 0.0) / s;
  } else if (LAW == LAW_CHORD) {
    // eq. 4's pair term |x_i - x_j| pushes x_i along (x_i - x_j) / |x_i - x_j|, whose axis is
    // c / |x_j - x_i|. The chord comes from the exact difference, not from 2 - 2 cos.
    w_over_s = inversesqrt(chord2);
  } else {
    w_over_s = cosv / s;
  }
  return s2 > MIN_S2 ? w_over_s : 0.0;
}

void main() {
  if (converged()) return;
  uint first = gl_GlobalInvocationID.x * TARGETS;
  if (first >= pc.n) return;

  vec3 xi[MAX_TARGETS];
  precise vec3 total[MAX_TARGETS];
  precise vec3 comp[MAX_TARGETS];
  for (uint t = 0u; t < TARGETS; ++t) {
    uint i = min(first + t, pc.n - 1u);
    xi[t] = pos[i].xyz;
    // A pass split over dispatches (MAX_J_PER_DISPATCH) carries its sums in partial[].
    total[t] = pc.j_begin > 0u ? partial[2u * i].xyz : vec3(0.0);
    comp[t] = pc.j_begin > 0u ? partial[2u * i + 1u].xyz : vec3(0.0);
  }

  // SUMMATION_PLAIN: one block spanning this dispatch's j, so part[] is the plain running sum.
  uint stride = SUMMATION == SUMMATION_PLAIN ? pc.j_end - pc.j_begin : BLOCK;
  for (uint j0 = pc.j_begin; j0 < pc.j_end; j0 += stride) {
    vec3 part[MAX_TARGETS];
    for (uint t = 0u; t < TARGETS; ++t) part[t] = vec3(0.0);
    uint j1 = SUMMATION == SUMMATION_PLAIN ? pc.j_end : min(j0 + BLOCK, pc.j_end);
    for (uint j = j0; j < j1; ++j) {
      vec3 xj = pos[j].xyz;
      for (uint t = 0u; t < TARGETS; ++t) {
        // (x_j - x_i) x x_i equals x_j x x_i, but the difference is exact for close pairs,
        // so the cross product keeps full relative precision where it is smallest.
        vec3 dv = xj - xi[t];
        vec3 c = cross(dv, xi[t]);
        part[t] += c * weight_over_sin(dot(c, c), dot(xi[t], xj), LAW == LAW_CHORD ? dot(dv, dv) : 1.0);
      }
    }
    // Kahan: the outer sum over blocks keeps float32 accuracy at large N.
    for (uint t = 0u; t < TARGETS; ++t) {
      if (SUMMATION == SUMMATION_BLOCKED_KAHAN) {
        precise vec3 y = part[t] - comp[t];
        precise vec3 s = total[t] + y;
        comp[t] = (s - total[t]) - y;
        total[t] = s;
      } else {
        total[t] += part[t];
      }
    }
  }

  if (pc.j_end < pc.n) {
    for (uint t = 0u; t < TARGETS; ++t) {
      uint i = first + t;
      if (i >= pc.n) break;
      partial[2u * i] = vec4(total[t], 0.0);
      partial[2u * i + 1u] = vec4(comp[t], 0.0);
    }
    return;
  }

  for (uint t = 0u; t < TARGETS; ++t) {
    uint i = first + t;
    if (i >= pc.n) break;
    // |a| capped at pc.accel_cap (direction kept): with it every product below and in
    // move.comp stays finite for any valid qs, dt and N. Below the cap this is qs2 * total.
    vec3 tt = total[t];
    float m = max(max(abs(tt.x), abs(tt.y)), abs(tt.z));
    float len_total = m > 0.0 ? m * length(tt / m) : 0.0;  // no overflow in the squares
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
