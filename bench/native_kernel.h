#pragma once
// The native C++ version of one simulation iteration, in the same float32 arithmetic as
// shaders/move.comp and shaders/accel.comp (checked to the bit by sbn-speed): structure of arrays, vectorised over the
// targets i (`#pragma omp simd`, so each lane sums its j terms in the shader's order),
// OpenMP over i tiles. native_kernel.cpp is compiled once per instruction-set variant.
#include <cstdint>
#include <vector>

#include "sets/point_set.h"
#include "shaders/sim_interface.h"
#include "simulation/params.h"

namespace sbn::bench {

struct NativeState {
  Law law = Law::InverseSquare;
  bool round_antipode = false;  // accel.comp's SPEC_ROUND_ANTIPODE (rounds_antipode())
  sim_interface::SimPush pc{};  // the push block the device gets (sim_push()); pc.n particles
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

// x, y, z of each point, rounded to float: the layout native_init() reads.
std::vector<float> to_float_xyz(const Points& p);

// Sets up the state from float positions (velocities 0) with the push block and
// specialization GpuSimulation gives the shaders for these parameters, charge and antipode
// radius (GpuSimulation::qs(), antipode()), and computes the initial accelerations.
void native_init(NativeState& s, const NativeKernel& k, const std::vector<float>& xyz, const SimParams& p, double qs,
                 double antipode);

}  // namespace sbn::bench
