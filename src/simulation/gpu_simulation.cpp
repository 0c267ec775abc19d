#include "simulation/gpu_simulation.h"

#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

#include "shaders/accel.spv.h"
#include "shaders/move.spv.h"

namespace sbn {

namespace si = sim_interface;

// The host's view of the push block must be the shaders' (std430: scalars packed in order).
static_assert(sizeof(si::SimPush) == 40);
static_assert(offsetof(si::SimPush, n) == 0 && offsetof(si::SimPush, slot) == 4 && offsetof(si::SimPush, mode) == 8);
static_assert(offsetof(si::SimPush, dt) == 12 && offsetof(si::SimPush, max_step) == 16 &&
              offsetof(si::SimPush, damping) == 20 && offsetof(si::SimPush, qs2) == 24);
static_assert(offsetof(si::SimPush, tolerance) == 28 && offsetof(si::SimPush, accel_cap) == 32 &&
              offsetof(si::SimPush, antipode) == 36);
// The force laws reach accel.comp as their enum values, which laws.h takes from LAW_*.
// The CPU twin skips the same pairs as the shader.
static_assert(float(kMinSin2) == si::MIN_S2);

uint32_t checked_targets(uint32_t targets) {
  if (targets == 0 || targets > si::MAX_TARGETS)
    throw std::logic_error("accel.comp computes 1.." + std::to_string(si::MAX_TARGETS) +
                           " particles per invocation (MAX_TARGETS in shaders/sim_interface.h), not " +
                           std::to_string(targets));
  return targets;
}

namespace {
uint32_t bits_of(float f) { return std::bit_cast<uint32_t>(f); }
float float_of(uint32_t u) { return std::bit_cast<float>(u); }
// Largest multiple of 8 (the lavapipe SIMD width) up to 64 that still gives at least
// 4 workgroups, so both CPU threads get work even at small N.
uint32_t local_size_for(uint32_t items) {
  uint32_t local = 64;
  while (local > 8 && (items + local - 1) / local < 4) local /= 2;
  return local;
}
// lavapipe (gallivm) silently ends an invocation's loops once they have run 65535 iterations
// in all (LP_MAX_TGSI_LOOP_ITERATIONS; found in the renderer, docs/rendering.md). accel.comp
// loops N + N/32 times per invocation (its per-target loops are unrolled), so larger N would
// sum only part of the pairs. Measured: device and twin agree to 1.6e-7 at N = 16384.
uint32_t checked_n(const Device& device, size_t n) {
  constexpr size_t kLavapipeMaxN = 63000;
  if (device.is_lavapipe() && n > kLavapipeMaxN)
    throw std::invalid_argument("N = " + std::to_string(n) + " is above " + std::to_string(kLavapipeMaxN) +
                                ", where lavapipe would cut the all-pairs loop short (it ends shader loops after "
                                "65535 iterations); use another device (--device)");
  return uint32_t(n);
}

}  // namespace

GpuSimulation::GpuSimulation(const Device& device, const SimParams& params, const Points& start,
                             uint32_t iterations_per_submit, Summation summation)
    : GpuSimulation(device, set_up_run(params, start), iterations_per_submit, summation) {}

// Every member from n_ on may rely on a valid setup: set_up_run() has run, and checked_n()
// runs before the first buffer.
GpuSimulation::GpuSimulation(const Device& device, RunSetup setup, uint32_t iterations_per_submit, Summation summation)
    : device_(device),
      p_(setup.params),
      n_(checked_n(device, setup.start.size())),
      batch_(std::max(1u, iterations_per_submit)),
      qs_(setup.qs),
      antipode_(setup.antipode),
      targets_(checked_targets(targets_for(device))),
      move_local_(local_size_for(n_)),
      accel_local_(local_size_for((n_ + targets_ - 1) / targets_)),
      pos_(device, sizeof(float) * 4 * n_),
      vel_(device, sizeof(float) * 4 * n_),
      acc_(device, sizeof(float) * 4 * n_),
      steps_(device, sizeof(uint32_t) * (batch_ + 1)),
      move_(device, sbn_move_spv, sizeof(sbn_move_spv), si::BINDING_COUNT, sizeof(Push),
            {{si::SPEC_LOCAL_SIZE, move_local_}}),
      accel_(device, sbn_accel_spv, sizeof(sbn_accel_spv), si::BINDING_COUNT, sizeof(Push),
             {{si::SPEC_LOCAL_SIZE, accel_local_},
              {si::SPEC_LAW, uint32_t(p_.law)},
              {si::SPEC_TARGETS, targets_},
              {si::SPEC_SUMMATION, uint32_t(summation)},
              {si::SPEC_ROUND_ANTIPODE, uint32_t(rounds_antipode(p_, antipode_))}}),
      cmd_(device),
      timestamps_(device, 2),
      carried_step_(std::numeric_limits<float>::infinity()),
      start_report_(setup.report) {
  for (ComputePipeline* p : {&move_, &accel_})
    p->bind({{si::BINDING_POSITIONS, &pos_},
             {si::BINDING_VELOCITIES, &vel_},
             {si::BINDING_ACCELERATIONS, &acc_},
             {si::BINDING_STEPS, &steps_}});
  float* x = pos_.as<float>();
  for (uint32_t i = 0; i < n_; ++i) {
    x[4 * i + 0] = float(setup.start[i].x);
    x[4 * i + 1] = float(setup.start[i].y);
    x[4 * i + 2] = float(setup.start[i].z);
    x[4 * i + 3] = 0.0f;
  }
  record_initial();
}

si::SimPush sim_push(const SimParams& p, uint32_t n, double qs, double antipode, uint32_t slot, uint32_t mode) {
  return {.n = n,
          .slot = slot,
          .mode = mode,
          .dt = float(p.dt),
          .max_step = float(p.max_step),
          .damping = float(p.damping),
          .qs2 = float(qs * qs),
          .tolerance = float(p.tolerance),
          .accel_cap = float(std::min(acceleration_cap(p), 1e30)),
          .antipode = float(antipode)};
}

bool rounds_antipode(const SimParams& p, double antipode) { return antipode > 0.0 && p.law == Law::InverseSquare; }

GpuSimulation::Push GpuSimulation::push(uint32_t slot, uint32_t mode) const {
  return sim_push(p_, n_, qs_, antipode_, slot, mode);
}

uint32_t GpuSimulation::move_groups() const { return (n_ + move_local_ - 1) / move_local_; }
uint32_t GpuSimulation::accel_groups() const {
  uint32_t invocations = (n_ + targets_ - 1) / targets_;
  return (invocations + accel_local_ - 1) / accel_local_;
}

void GpuSimulation::record_initial() {
  cmd_.begin();
  Push pc = push(1, si::MODE_INITIAL);
  cmd_.dispatch(accel_, accel_groups(), &pc);
  cmd_.submit_and_wait();
}

RunResult GpuSimulation::run(uint32_t iterations) {
  RunResult r;
  const float tol = float(p_.tolerance);
  uint32_t* steps = steps_.as<uint32_t>();
  while (r.iterations < iterations && !(carried_step_ < tol)) {
    uint32_t count = std::min(batch_, iterations - r.iterations);
    steps[0] = bits_of(carried_step_);
    VkCommandBuffer cb = cmd_.begin();
    timestamps_.reset(cb);
    cmd_.fill(steps_, 4, VkDeviceSize(4) * count, 0);
    cmd_.barrier();
    timestamps_.write(cb, 0);
    for (uint32_t k = 0; k < count; ++k) {
      Push pc = push(k + 1, si::MODE_ITERATE);
      cmd_.dispatch(move_, move_groups(), &pc);
      cmd_.barrier();
      cmd_.dispatch(accel_, accel_groups(), &pc);
      cmd_.barrier();
    }
    timestamps_.write(cb, 1);
    cmd_.submit_and_wait();
    r.device_seconds += timestamps_.seconds_between(0, 1);
    // Iteration k ran iff steps[k] (the previous iteration's max step) was >= tol.
    for (uint32_t k = 0; k < count && !(float_of(steps[k]) < tol); ++k) {
      ++r.iterations;
      carried_step_ = float_of(steps[k + 1]);
    }
  }
  r.reason = carried_step_ < tol ? StopReason::Converged : StopReason::IterationLimit;
  r.last_max_step = carried_step_;
  return r;
}

Points GpuSimulation::positions() const {
  Points out(n_);
  const float* x = pos_.as<float>();
  for (uint32_t i = 0; i < n_; ++i) out[i] = glm::dvec3(x[4 * i], x[4 * i + 1], x[4 * i + 2]);
  return out;
}

std::vector<glm::dvec3> GpuSimulation::accelerations() const {
  std::vector<glm::dvec3> out(n_);
  const float* a = acc_.as<float>();
  for (uint32_t i = 0; i < n_; ++i) out[i] = glm::dvec3(a[4 * i], a[4 * i + 1], a[4 * i + 2]);
  return out;
}

}  // namespace sbn
