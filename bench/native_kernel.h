#pragma once
// The native C++ version of one simulation iteration, in the same float32 arithmetic as
// shaders/move.comp and shaders/accel.comp (checked to the bit by sbn-speed): structure of arrays, vectorised over the
// targets i (`#pragma omp simd`, so each lane sums its j terms in the shader's order),
// OpenMP over i tiles. native_kernel.cpp is compiled once per instruction-set variant.
#include <cstdint>
#include <vector>

#include "simulation/params.h"

namespace sbn::bench {

struct NativeState {
  uint32_t n = 0;
  uint32_t law = 0;  // sbn::Law value: 0 inverse square, 1 cosine (hemisphere), 2 cosine (all), 3 chord
  float dt = 0, max_step = 0, damping = 0, qs2 = 0;
  float cap = 0;       // |a| cap (the shader's pc.accel_cap)
  float antipode = 0;  // inverse square: the antipode rounding's radius (pc.antipode); 0 = off
  std::vector<float> x, y, z, vx, vy, vz, ax, ay, az;
  // Scratch for the new accelerations.
  std::vector<float> nx, ny, nz;
};

struct NativeKernel {
  const char* name;   // e.g. "native (-march=native)"
  const char* flags;  // the extra compile flags of this variant
  // a = qs2 * sum_j w(theta_ij)/|c| * c, c = (x_j - x_i) x x_i, |a| capped, as accel.comp.
  void (*accelerate)(const NativeState& s, float* ax, float* ay, float* az);
  // One iteration of Algorithm 1 (move, accelerate, velocity update); returns the largest |d|.
  float (*iterate)(NativeState& s);
};

// Variants, each from its own compilation of native_kernel.cpp.
// -march=native: with GCC 12 on this AVX-512 CPU that means AVX-512VL instructions (32 vector
// registers, mask registers) on 256-bit vectors, GCC's default preferred width here.
extern const NativeKernel kNativeMarchNative;
extern const NativeKernel kNativeWidth512;  // -march=native -mprefer-vector-width=512
// -march=native -mno-avx512f: AVX2 only (16 ymm registers, no mask registers). lavapipe's
// JIT code on this CPU is 256-bit but AVX-512VL-encoded (32 registers, masks), like
// kNativeMarchNative (docs/speed.md).
extern const NativeKernel kNativeAvx2;

// Sets up the state from float positions (velocities 0) and computes the initial accelerations.
void native_init(NativeState& s, const NativeKernel& k, const std::vector<float>& xyz, uint32_t law, float dt,
                 float max_step, float damping, float qs2, float cap, float antipode);
// The same with the float32 values GpuSimulation gives the shaders for these parameters,
// charge and antipode radius (GpuSimulation::qs(), antipode()).
void native_init(NativeState& s, const NativeKernel& k, const std::vector<float>& xyz, const SimParams& p, double qs,
                 double antipode);

}  // namespace sbn::bench
