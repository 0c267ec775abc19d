// Shared by move.comp and accel.comp: buffers, push constants and the rotation.
// Kept in step with src/simulation/gpu_simulation.cpp (layout) and cpu_twin.cpp (math).
#ifndef SBN_SIM_COMMON_GLSL
#define SBN_SIM_COMMON_GLSL

layout(local_size_x_id = 0) in;

// xyz used; w padding keeps 16-byte aligned loads.
layout(std430, binding = 0) buffer Positions { vec4 pos[]; };
layout(std430, binding = 1) buffer Velocities { vec4 vel[]; };
layout(std430, binding = 2) buffer Accelerations { vec4 acc[]; };
// steps[k]: float bits of the largest displacement of iteration k-1 of this batch
// (steps[0] is carried over from the previous batch). atomicMax on the bits of
// non-negative floats orders them like the floats.
layout(std430, binding = 3) buffer Steps { uint steps[]; };

layout(push_constant) uniform Push {
  uint n;
  uint slot;        // this iteration writes steps[slot] and reads steps[slot - 1]
  uint mode;        // 0: iteration, 1: initial acceleration only
  float dt;
  float max_step;   // D
  float damping;    // S
  float qs2;        // qs^2
  float tolerance;  // stop when the previous iteration moved nothing more than this
  float accel_cap;  // |a| <= this (1e7 D / dt^2, see acceleration_cap in params.h)
} pc;

const uint MODE_ITERATE = 0u;
const uint MODE_INITIAL = 1u;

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
