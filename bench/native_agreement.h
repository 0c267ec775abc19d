#pragma once
// Does the native loop (native_kernel.cpp) compute what the shaders compute? Runs both on
// starts built to reach every branch of accel.comp and move.comp (pairs with |c|^2 <= MIN_S2,
// exact and near antipodes with and without the antipode rounding, a zero total, the |a| cap
// and the move and velocity clamps, every law of kLaws) and compares every float32 of the
// accelerations and positions, bit for bit.
#include <cstdint>
#include <string>
#include <vector>

#include "device/device.h"
#include "native_kernel.h"

namespace sbn::bench {

// How often each branch was taken, counted on the start (pairs i != j, targets) and in the
// first iteration (moves, velocities), in the shaders' float32 arithmetic.
struct BranchCensus {
  uint64_t zero_pairs = 0;          // |c|^2 == 0: coincident or exactly antipodal (dropped)
  uint64_t tiny_pairs = 0;          // 0 < |c|^2 <= MIN_S2 (dropped; an `s2 > 0` test keeps them)
  uint64_t rounded_pairs = 0;       // inverse square with rounding: -cos * antipode > s
  uint32_t zero_totals = 0;         // targets whose sum is exactly 0 (m == 0 in the safe length)
  uint32_t capped = 0;              // targets with |total| qs2 > cap
  uint32_t moves_clamped = 0;       // first move with |d| > D
  uint32_t moves_zero = 0;          // first move with |d| == 0 (rotate_by_axis returns x)
  uint32_t velocities_clamped = 0;  // first velocity update with |w| > D / dt
};

struct Difference {
  uint64_t floats = 0;     // float32 values compared
  uint64_t differing = 0;  // of those, how many differ in any bit
  uint32_t max_ulps = 0;   // largest difference, in units in the last place
};

struct AgreementRow {
  std::string name;  // e.g. "edge pairs, no rounding"
  uint32_t n = 0;
  uint32_t law = 0;
  uint32_t iterations = 0;  // iterations run after the initial accelerations
  BranchCensus census;
  // The native kernel against the device: initial accelerations, then positions and
  // accelerations after `iterations`.
  Difference native;
  // scalar_accelerations() (accel.comp transcribed target by target) against the device's
  // initial accelerations.
  Difference scalar;
};

// Every case, on `device` (GpuSimulation) against `kernel`.
std::vector<AgreementRow> check_agreement(const Device& device, const NativeKernel& kernel);

// Starts the device path never sees (prepare_start would jitter them: duplicates, pairs
// 1e-7..5e-7 rad apart): the kernel's initial accelerations against the scalar transcription.
struct ScalarRow {
  std::string name;
  uint32_t n = 0, law = 0;
  Difference scalar;
};
std::vector<ScalarRow> check_raw_starts(const NativeKernel& kernel);

}  // namespace sbn::bench
