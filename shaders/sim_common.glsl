// Shared by move.comp and accel.comp: buffers, push constants and the rotation. The
// layout (push block, bindings, ids, modes) is sim_interface.h, which the host includes
// too; the math is kept in step with src/simulation/cpu_twin.cpp.
#ifndef SBN_SIM_COMMON_GLSL
#define SBN_SIM_COMMON_GLSL

#include "sim_interface.h"

layout(local_size_x_id = SPEC_LOCAL_SIZE) in;

layout(std430, binding = BINDING_POSITIONS) buffer Positions { vec4 pos[]; };
layout(std430, binding = BINDING_VELOCITIES) buffer Velocities { vec4 vel[]; };
layout(std430, binding = BINDING_ACCELERATIONS) buffer Accelerations { vec4 acc[]; };
// steps[k]: float bits of the largest displacement of iteration k-1 of this batch
// (steps[0] is carried over from the previous batch). atomicMax on the bits of
// non-negative floats orders them like the floats.
layout(std430, binding = BINDING_STEPS) buffer Steps { uint steps[]; };
layout(std430, binding = BINDING_PARTIALS) buffer Partials { vec4 partial[]; };

bool converged() {
  return pc.mode == MODE_ITERATE && uintBitsToFloat(steps[pc.slot - 1u]) < pc.tolerance;
}

// Rotates x about axis d/|d| by phi = |d| (Rodrigues). sin and 1-cos come from their
// series (exact to 1e-9 for phi <= 0.25), so no device trig is involved.
vec3 rotate_by_axis(vec3 x, vec3 d, float phi) {
  if (phi <= 0.0) return x;
  float phi2 = phi * phi;
  vec3 k = d / phi;
  float s = phi * (1.0 - phi2 / 6.0 * (1.0 - phi2 / 20.0 * (1.0 - phi2 / 42.0)));
  float one_minus_c = phi2 / 2.0 * (1.0 - phi2 / 12.0 * (1.0 - phi2 / 30.0));
  vec3 r = x * (1.0 - one_minus_c) + cross(k, x) * s + k * (dot(k, x) * one_minus_c);
  return r * inversesqrt(dot(r, r));
}

#endif
