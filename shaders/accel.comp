#version 450
// Algorithm 1, steps 2 and 3: the angular acceleration at the new positions (all pairs),
// then the damped, clamped velocity update.
#extension GL_GOOGLE_include_directive : require
#include "sim_common.glsl"

layout(constant_id = 1) const uint LAW = 0u;      // 0 inverse square, 1 cosine (hemisphere), 2 cosine (all)
layout(constant_id = 2) const uint TARGETS = 4u;  // particles per invocation: they share each x_j load
const uint MAX_TARGETS = 8u;
const uint BLOCK = 32u;  // j terms summed per partial sum, before the compensated outer sum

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
    float theta = angle_between(s, cosv);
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

  for (uint j0 = 0u; j0 < pc.n; j0 += BLOCK) {
    vec3 part[MAX_TARGETS];
    for (uint t = 0u; t < TARGETS; ++t) part[t] = vec3(0.0);
    uint j1 = min(j0 + BLOCK, pc.n);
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
      precise vec3 y = part[t] - comp[t];
      precise vec3 s = total[t] + y;
      comp[t] = (s - total[t]) - y;
      total[t] = s;
    }
  }

  for (uint t = 0u; t < TARGETS; ++t) {
    uint i = first + t;
    if (i >= pc.n) break;
    vec3 a_new = pc.qs2 * total[t];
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
