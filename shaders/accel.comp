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

// angle_between (the atan2 without the device's), law_weight_over_sin (one branch per
// LAW_*), kahan_add and safe_length: sim_float.h (through sim_common.glsl), which the native
// transcriptions include too.

float weight_over_sin(float s2, float cosv, float chord2) {
  return law_weight_over_sin(LAW, ROUND_ANTIPODE != 0u, s2, cosv, chord2, pc.antipode);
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
        kahan_add(total[t], comp[t], part[t]);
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
    float len_total = safe_length(total[t]);  // no overflow in the squares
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
