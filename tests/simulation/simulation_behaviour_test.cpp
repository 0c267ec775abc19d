// What the simulator promises: quality targets, unit norms, stopping, determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <stdexcept>

#include "metrics/energy.h"
#include "sets/basic_sets.h"
#include "simulation/cpu_twin.h"
#include "simulation/gpu_simulation.h"
#include "simulation/simulation.h"
#include "support/vulkan_test.h"

namespace sbn {
namespace {

class Simulation : public test::VulkanTest {};

Points run_default(const Device& device, uint32_t n, uint64_t seed, RunResult* result = nullptr) {
  SimParams p;
  p.tolerance = 1e-6;
  GpuSimulation sim(device, p, random_points(n, seed));
  RunResult r = sim.run(4000);
  if (result) *result = r;
  return sim.positions();
}

// lavapipe's loop limit no longer bounds N: the all-pairs pass is split over dispatches
// (GpuSplit.SplitPassChangesNoBit in twin_agreement_test.cpp).

// make_simulation() is only a switch: each engine gives the bits its own class gives, and
// both refuse bad parameters and starts the same way (before any device buffer exists).
TEST_F(Simulation, FactoryBuildsEachEngineAndBothRefuseBadInput) {
  EXPECT_EQ(parse_engine("gpu"), Engine::Gpu);
  EXPECT_EQ(parse_engine("cpu"), Engine::Cpu);
  EXPECT_THROW(parse_engine("tpu"), std::invalid_argument);
  SimParams p;
  p.tolerance = 0.0;
  const Points start = random_points(50, 4);
  GpuSimulation gpu(device(), p, start);
  CpuSimulation cpu(p, start);
  gpu.run(30);
  cpu.run(30);
  auto made_gpu = make_simulation(Engine::Gpu, &device(), p, start);
  auto made_cpu = make_simulation(Engine::Cpu, nullptr, p, start);
  made_gpu->run(30);
  made_cpu->run(30);
  Points a = gpu.positions(), b = made_gpu->positions(), c = cpu.positions(), d = made_cpu->positions();
  EXPECT_EQ(0, std::memcmp(a.data(), b.data(), a.size() * sizeof(a[0])));
  EXPECT_EQ(0, std::memcmp(c.data(), d.data(), c.size() * sizeof(c[0])));
  EXPECT_EQ(made_gpu->engine_name(), device().name());
  EXPECT_EQ(made_cpu->qs(), default_qs(50, p.law));
  EXPECT_THROW(make_simulation(Engine::Gpu, nullptr, p, start), std::invalid_argument);
  SimParams bad = p;
  bad.max_step = 2 * kMaxStep;
  Points nan_start = start;
  nan_start[7].y = NAN;
  for (Engine e : {Engine::Gpu, Engine::Cpu}) {
    EXPECT_THROW(make_simulation(e, &device(), bad, start), std::invalid_argument);
    EXPECT_THROW(make_simulation(e, &device(), p, nan_start), std::invalid_argument);
    EXPECT_THROW(make_simulation(e, &device(), p, Points{{0, 0, 1}}), std::invalid_argument);
  }
}

TEST_F(Simulation, FibonacciEnergyMatchesThePaper) { EXPECT_NEAR(energy(fibonacci_points(64)), 4.0161e-2, 5e-6); }

TEST_F(Simulation, DefaultsBeatThePaperAndFibonacci) {
  double e64 = energy(run_default(device(), 64, 1));
  double e256 = energy(run_default(device(), 256, 1));
  std::printf("[ measure ] seed 1: E(64) = %.6e, E(256) = %.6e\n", e64, e256);
  EXPECT_LT(e64, 3.976e-2);
  EXPECT_LT(e64, energy(fibonacci_points(64)));
  EXPECT_LT(e256, 1.4070e-2);
  EXPECT_LT(e256, energy(fibonacci_points(256)));
}

TEST_F(Simulation, PointsStayUnitLengthOver10kIterations) {
  SimParams p;
  p.tolerance = 0.0;  // never stop early
  GpuSimulation sim(device(), p, random_points(128, 5));
  RunResult r = sim.run(10000);
  EXPECT_EQ(r.iterations, 10000u);
  EXPECT_EQ(r.reason, StopReason::IterationLimit);
  double worst = 0.0;
  for (const auto& x : sim.positions()) worst = std::max(worst, std::abs(glm::length(x) - 1.0));
  std::printf("[ measure ] max | |x| - 1 | after 10k iterations: %.3e\n", worst);
  EXPECT_LT(worst, 1e-6);
}

TEST_F(Simulation, StopsOnConvergenceAndSaysSo) {
  RunResult r;
  run_default(device(), 256, 1, &r);
  EXPECT_EQ(r.reason, StopReason::Converged);
  EXPECT_LT(r.last_max_step, 1e-6);
  EXPECT_LT(r.iterations, 4000u);
  EXPECT_GT(r.iterations, 10u);
}

TEST_F(Simulation, ContinuingARunEqualsOneLongRun) {
  SimParams p;
  p.tolerance = 0.0;
  GpuSimulation once(device(), p, random_points(100, 2), 64);
  once.run(300);
  GpuSimulation twice(device(), p, random_points(100, 2), 64);
  twice.run(100);
  twice.run(200);
  Points a = once.positions(), b = twice.positions();
  EXPECT_EQ(0, std::memcmp(a.data(), b.data(), a.size() * sizeof(a[0])));
}

TEST_F(Simulation, SameSeedSameDeviceSameBits) {
  Points a = run_default(device(), 200, 9), b = run_default(device(), 200, 9);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(0, std::memcmp(a.data(), b.data(), a.size() * sizeof(a[0])));
  Points c = run_default(device(), 200, 10);
  EXPECT_NE(0, std::memcmp(a.data(), c.data(), a.size() * sizeof(a[0])));
}

}  // namespace
}  // namespace sbn
