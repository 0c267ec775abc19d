#version 450
// Writes the points of the largest table at the default cut-off (const array) and a large
// one (storage buffer bound to the .bin payload) plus their header checksums, for run_shader
// to compare with the .bin; run_shader also bounds the driver's compile time of the pair.
#extension GL_GOOGLE_include_directive : require
#include "sbn_0032.h"
#include "sbn_0064.h"
#include "sbn_2048.h"
#if SBN_0032_IN_BUFFER || !SBN_0064_IN_BUFFER || !SBN_2048_IN_BUFFER || SBN_CONST_ARRAY_MAX_N != SBN_0032_N
#error "expected sbn_0032 (at the default cut-off) as a const array and sbn_0064, sbn_2048 in storage buffers"
#endif

layout(local_size_x = 64) in;
layout(std430, set = 0, binding = 0) SBN_2048_BUFFER;
layout(std430, set = 0, binding = 1) writeonly buffer Points { float o[]; };
layout(std430, set = 0, binding = 2) writeonly buffer Sums { uint sums[4]; };

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i < SBN_0032_N) {
    vec3 p = SBN_0032_POINT(i);
    o[3u * i] = p.x;
    o[3u * i + 1u] = p.y;
    o[3u * i + 2u] = p.z;
  }
  if (i < SBN_2048_N) {
    vec3 p = SBN_2048_POINT(i);
    uint at = 3u * (SBN_0032_N + i);
    o[at] = p.x;
    o[at + 1u] = p.y;
    o[at + 2u] = p.z;
  }
  if (i == 0u) {
    sums[0] = SBN_0032_CHECKSUM_HI;
    sums[1] = SBN_0032_CHECKSUM_LO;
    sums[2] = SBN_2048_CHECKSUM_HI;
    sums[3] = SBN_2048_CHECKSUM_LO;
  }
}
