#version 450
// Prototype variants of shaders/accel.comp for bench/sbn-speed-proto (never used by the
// project): same arithmetic, same summation order per target, different ways of getting
// x_j to the lanes. Compiled several times with -DVARIANT=... -DMAX_TARGETS_VALUE=...
//   VARIANT 0: accel.comp's loop (x_j loaded from the storage buffer by every lane).
//   VARIANT 1: x_j staged through a shared-memory tile of BLOCK points per workgroup.
//   VARIANT 2: each lane loads one x_j of a run of gl_SubgroupSize, subgroupBroadcast
//              hands it to the others (one load per lane per subgroup-size j's).
//   VARIANT 3: as 2, with the broadcast loop unrolled by 8 (constant lane indices).
//   VARIANT 4: cost probe, not a candidate: x_j never loaded, made from the previous one by
//              3 multiplies and 3 adds (wrong forces, same work per pair): what the
//              loop costs without any x_j load.
//   VARIANT 5: accel.comp's loads, the j loop unrolled by 4 by hand (remainder loop after),
//              so lavapipe's per-iteration loop overhead (exec-mask tests, masked writes
//              of the loop-carried partial sums) is paid once per 4 j's.
// FAST_MINMAX=1: min/max written as compare + select, which LLVM emits as one vminps /
// vmaxps, where GLSL min/max carry NaN rules that lavapipe pays for with extra compares and
// blends (no NaN reaches them here: s >= 0 and |c| are finite).
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_basic : enable
#extension GL_KHR_shader_subgroup_ballot : enable
#include "sim_common.glsl"

#ifndef VARIANT
#define VARIANT 0
#endif
#ifndef FAST_MINMAX
#define FAST_MINMAX 0
#endif
#if FAST_MINMAX
#define MIN_(a, b) ((b) < (a) ? (b) : (a))
#define MAX_(a, b) ((a) < (b) ? (b) : (a))
#else
#define MIN_(a, b) min(a, b)
#define MAX_(a, b) max(a, b)
#endif
#ifndef MAX_TARGETS_VALUE
#define MAX_TARGETS_VALUE 8
#endif

layout(constant_id = 1) const uint LAW = 0u;
layout(constant_id = 2) const uint TARGETS = 4u;
const uint MAX_TARGETS = MAX_TARGETS_VALUE;
const uint BLOCK = 32u;
const float MIN_THETA = 1e-6;

float angle_between(float s, float c) {
  float ac = abs(c);
  float t = MIN_(s, ac) / MAX_(s, ac);
  float t2 = t * t;
  float p = t * (1.0 + t2 * (-0.3333314528 + t2 * (0.1999355085 + t2 * (-0.1420889944 + t2 * (0.1065626393 +
            t2 * (-0.0752896400 + t2 * (0.0429096138 + t2 * (-0.0161657367 + t2 * 0.0028662257))))))));
  float r = s > ac ? 1.5707963268 - p : p;
  return c < 0.0 ? 3.1415926536 - r : r;
}

float weight_over_sin(float s2, float cosv) {
  float s = sqrt(s2);
  float w_over_s;
  if (LAW == 0u) {
    float theta = MAX_(angle_between(s, cosv), MIN_THETA);
    w_over_s = 1.0 / (theta * theta * s);
  } else if (LAW == 1u) {
    w_over_s = MAX_(cosv, 0.0) / s;
  } else {
    w_over_s = cosv / s;
  }
  return s2 > 0.0 ? w_over_s : 0.0;
}

vec3 xi[MAX_TARGETS];
vec3 part[MAX_TARGETS];

void add_pairs(vec3 xj) {
  for (uint t = 0u; t < TARGETS; ++t) {
    vec3 c = cross(xj - xi[t], xi[t]);
    part[t] += c * weight_over_sin(dot(c, c), dot(xi[t], xj));
  }
}

#if VARIANT == 1
shared vec4 tile[BLOCK];
#endif

void main() {
  if (converged()) return;
  uint first = gl_GlobalInvocationID.x * TARGETS;
#if VARIANT == 0
  if (first >= pc.n) return;
#endif
  // Variants 1-3 keep every lane alive (barriers, broadcasts) and only skip the stores.

  precise vec3 total[MAX_TARGETS];
  precise vec3 comp[MAX_TARGETS];
  for (uint t = 0u; t < TARGETS; ++t) {
    xi[t] = pos[min(first + t, pc.n - 1u)].xyz;
    total[t] = vec3(0.0);
    comp[t] = vec3(0.0);
  }

  for (uint j0 = 0u; j0 < pc.n; j0 += BLOCK) {
    for (uint t = 0u; t < TARGETS; ++t) part[t] = vec3(0.0);
    uint j1 = min(j0 + BLOCK, pc.n);
#if VARIANT == 0
    for (uint j = j0; j < j1; ++j) add_pairs(pos[j].xyz);
#elif VARIANT == 1
    barrier();
    for (uint k = gl_LocalInvocationID.x; k < BLOCK; k += gl_WorkGroupSize.x)
      tile[k] = pos[min(j0 + k, pc.n - 1u)];
    barrier();
    for (uint j = j0; j < j1; ++j) add_pairs(tile[j - j0].xyz);
#elif VARIANT == 2
    for (uint jb = j0; jb < j1; jb += gl_SubgroupSize) {
      vec3 mine = pos[min(jb + gl_SubgroupInvocationID, pc.n - 1u)].xyz;
      uint count = min(gl_SubgroupSize, j1 - jb);
      for (uint k = 0u; k < count; ++k) add_pairs(subgroupBroadcast(mine, k));
    }
#elif VARIANT == 5
    uint j = j0;
    for (; j + 4u <= j1; j += 4u) {
      add_pairs(pos[j].xyz);
      add_pairs(pos[j + 1u].xyz);
      add_pairs(pos[j + 2u].xyz);
      add_pairs(pos[j + 3u].xyz);
    }
    for (; j < j1; ++j) add_pairs(pos[j].xyz);
#elif VARIANT == 4
    vec3 xj = xi[0].yzx;
    for (uint j = j0; j < j1; ++j) {
      xj = xj.yzx * 0.999 + 0.001;
      add_pairs(xj);
    }
#else
    for (uint jb = j0; jb < j1; jb += 8u) {
      vec3 mine = pos[min(jb + gl_SubgroupInvocationID % 8u, pc.n - 1u)].xyz;
      if (jb + 8u <= j1) {
        add_pairs(subgroupBroadcast(mine, 0u));
        add_pairs(subgroupBroadcast(mine, 1u));
        add_pairs(subgroupBroadcast(mine, 2u));
        add_pairs(subgroupBroadcast(mine, 3u));
        add_pairs(subgroupBroadcast(mine, 4u));
        add_pairs(subgroupBroadcast(mine, 5u));
        add_pairs(subgroupBroadcast(mine, 6u));
        add_pairs(subgroupBroadcast(mine, 7u));
      } else {
        for (uint k = 0u; k < j1 - jb; ++k) add_pairs(subgroupBroadcast(mine, k));
      }
    }
#endif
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
