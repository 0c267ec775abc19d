#pragma once
// The simulation on a Vulkan device: positions, velocities and accelerations stay in device
// buffers; each submission records a batch of iterations (move, then accelerate + velocity
// update, with barriers) and the host reads back only the per-iteration max displacement.
#include <memory>
#include <vector>

#include "device/buffer.h"
#include "device/commands.h"
#include "device/compute_pipeline.h"
#include "device/device.h"
#include "device/timestamps.h"
#include "sets/point_set.h"
#include "shaders/sim_interface.h"
#include "simulation/params.h"
#include "simulation/simulation.h"

namespace sbn {

// How accel.comp sums the N pair terms of one particle (a specialization constant). Only
// BlockedKahan is used by the tools; the others exist to measure what it buys
// (docs/numerics.md).
enum class Summation : uint32_t {
  BlockedKahan = sim_interface::SUMMATION_BLOCKED_KAHAN,  // 32-term partial sums, Kahan-added (default)
  Plain = sim_interface::SUMMATION_PLAIN,                 // one float32 running sum over j
  Blocked = sim_interface::SUMMATION_BLOCKED,             // 32-term partial sums, added plainly
};

// Particles per invocation of the all-pairs shader, checked against the shader's arrays:
// throws std::logic_error for 0 or above sim_interface::MAX_TARGETS.
uint32_t checked_targets(uint32_t targets);

// The push block a run's dispatches get (slot and mode per dispatch) and its
// SPEC_ROUND_ANTIPODE value: GpuSimulation records these, and the native transcription of
// the shaders (bench/native_kernel.cpp) takes the same values from here.
sim_interface::SimPush sim_push(const SimParams& p, uint32_t n, double qs, double antipode, uint32_t slot,
                                uint32_t mode);
bool rounds_antipode(const SimParams& p, double antipode);

class GpuSimulation : public Simulation {
 public:
  // set_up_run() and the device's limits first, so bad parameters or starts throw before
  // any buffer or pipeline exists (degenerate starts are jittered). Then uploads the start
  // and computes the initial accelerations (velocities start at 0).
  // j_per_dispatch: pair terms accel.comp sums per dispatch (0: MAX_J_PER_DISPATCH; tests
  // force small values to exercise a split pass); a multiple of BLOCK, else std::logic_error.
  GpuSimulation(const Device& device, const SimParams& params, const Points& start, uint32_t iterations_per_submit = 64,
                Summation summation = Summation::BlockedKahan, uint32_t j_per_dispatch = 0);
  RunResult run(uint32_t iterations) override;
  Points positions() const override;
  std::vector<glm::dvec3> accelerations() const override;
  double qs() const override { return qs_; }
  const StartReport& start_report() const override { return start_report_; }
  double antipode() const override { return antipode_; }
  std::string engine_name() const override { return device_.name(); }
  // Dispatch shape of the all-pairs kernel (for reports).
  uint32_t accel_local_size() const { return accel_local_; }
  uint32_t targets_per_invocation() const { return targets_; }

 private:
  using Push = sim_interface::SimPush;
  // Particles per invocation of the all-pairs shader (they share each x_j load): 16 on
  // lavapipe, where it measured 10-20% faster than 8 (docs/speed.md); 8 elsewhere, to keep
  // register pressure GPU-sized. The result is bit-identical either way: each particle's
  // sum runs over j in the same order.
  static uint32_t targets_for(const Device& device) { return device.is_lavapipe() ? 16 : 8; }
  GpuSimulation(const Device& device, RunSetup setup, uint32_t iterations_per_submit, Summation summation,
                uint32_t j_per_dispatch);
  void record_initial();
  void record_accel(Push pc);  // the all-pairs pass, split into dispatches of j_chunk_ terms
  Push push(uint32_t slot, uint32_t mode) const;
  uint32_t move_groups() const;
  uint32_t accel_groups() const;

  const Device& device_;
  SimParams p_;
  uint32_t n_, j_chunk_, batch_;
  double qs_, antipode_;
  uint32_t targets_, move_local_, accel_local_;
  Buffer pos_, vel_, acc_, steps_, partials_;
  ComputePipeline move_, accel_;
  Commands cmd_;
  Timestamps timestamps_;
  float carried_step_;  // largest displacement of the last iteration run (+inf before any)
  StartReport start_report_;
};

}  // namespace sbn
