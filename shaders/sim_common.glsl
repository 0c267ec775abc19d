// Shared by move.comp and accel.comp: buffers, push constants and the float functions. The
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

// rotate_by_axis, with the other float functions the native transcriptions share.
#include "sim_float.h"

#endif
