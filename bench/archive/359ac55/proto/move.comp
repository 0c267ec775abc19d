#version 450
// Algorithm 1, step 1: rotate every particle by d = w dt + a dt^2 / 2, |d| clamped to D.
#extension GL_GOOGLE_include_directive : require
#include "sim_common.glsl"

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= pc.n || converged()) return;
  vec3 d = vel[i].xyz * pc.dt + acc[i].xyz * (0.5 * pc.dt * pc.dt);
  float len = length(d);
  if (len > pc.max_step) {
    d *= pc.max_step / len;
    len = pc.max_step;
  }
  pos[i] = vec4(rotate_by_axis(pos[i].xyz, d, len), 0.0);
  atomicMax(steps[pc.slot], floatBitsToUint(len));
}
