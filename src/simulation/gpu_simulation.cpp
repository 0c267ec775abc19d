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
static_assert(sizeof(si::SimPush) == 48);
static_assert(offsetof(si::SimPush, n) == 0 && offsetof(si::SimPush, slot) == 4 && offsetof(si::SimPush, mode) == 8);
static_assert(offsetof(si::SimPush, dt) == 12 && offsetof(si::SimPush, max_step) == 16 &&
              offsetof(si::SimPush, damping) == 20 && offsetof(si::SimPush, qs2) == 24);
static_assert(offsetof(si::SimPush, tolerance) == 28 && offsetof(si::SimPush, accel_cap) == 32 &&
              offsetof(si::SimPush, antipode) == 36);
static_assert(offsetof(si::SimPush, j_begin) == 40 && offsetof(si::SimPush, j_end) == 44);
// A split pass keeps accel.comp's 32-term blocks whole, so it changes no bit.
static_assert(si::MAX_J_PER_DISPATCH % si::BLOCK == 0);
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
// therefore sums at most MAX_J_PER_DISPATCH pair terms per dispatch and carries its sums to
// the next dispatch (chunk_pairs), on every device.
uint32_t checked_chunk(uint32_t j_per_dispatch) {
  if (j_per_dispatch == 0) return si::MAX_J_PER_DISPATCH;
  if (j_per_dispatch % si::BLOCK || j_per_dispatch > si::MAX_J_PER_DISPATCH)
    throw std::logic_error("pair terms per dispatch must be a multiple of " + std::to_string(si::BLOCK) + " up to " +
                           std::to_string(si::MAX_J_PER_DISPATCH) + ", not " + std::to_string(j_per_dispatch));
  return j_per_dispatch;
}

}  // namespace

GpuSimulation::GpuSimulation(const Device& device, const SimParams& params, const Points& start,
                             uint32_t iterations_per_submit, Summation summation, uint32_t j_per_dispatch)
    : GpuSimulation(device, set_up_run(params, start), iterations_per_submit, summation, j_per_dispatch) {}

// Every member from n_ on may rely on a valid setup: set_up_run() has run, and checked_chunk()
// runs before the first buffer.
GpuSimulation::GpuSimulation(const Device& device, RunSetup setup, uint32_t iterations_per_submit, Summation summation,
                             uint32_t j_per_dispatch)
    : device_(device),
      p_(setup.params),
      n_(uint32_t(setup.start.size())),
      j_chunk_(checked_chunk(j_per_dispatch)),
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
      partials_(device, sizeof(float) * 8 * n_),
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
             {si::BINDING_STEPS, &steps_},
             {si::BINDING_PARTIALS, &partials_}});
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
          .antipode = float(antipode),
          .j_begin = 0,
          .j_end = n};
}

bool rounds_antipode(const SimParams& p, double antipode) { return antipode > 0.0 && p.law == Law::InverseSquare; }

GpuSimulation::Push GpuSimulation::push(uint32_t slot, uint32_t mode) const {
  return sim_push(p_, n_, qs_, antipode_, slot, mode);
}

void GpuSimulation::record_accel(Push pc) {
  for (uint32_t j = 0; j < n_; j += j_chunk_) {
    pc.j_begin = j;
    pc.j_end = std::min(n_, j + j_chunk_);
    cmd_.dispatch(accel_, accel_groups(), &pc);
    if (pc.j_end < n_) cmd_.barrier();
  }
}

uint32_t GpuSimulation::move_groups() const { return (n_ + move_local_ - 1) / move_local_; }
uint32_t GpuSimulation::accel_groups() const {
  uint32_t invocations = (n_ + targets_ - 1) / targets_;
  return (invocations + accel_local_ - 1) / accel_local_;
}

void GpuSimulation::record_initial() {
  cmd_.begin();
  record_accel(push(1, si::MODE_INITIAL));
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
      record_accel(pc);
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
