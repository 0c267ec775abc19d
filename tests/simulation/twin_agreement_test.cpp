// The shader against its double-precision twin: one force evaluation on the same
// positions, and the quality a whole run reaches.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "metrics/energy.h"
#include "sets/basic_sets.h"
#include "simulation/cpu_twin.h"
#include "simulation/gpu_simulation.h"
#include "support/force_error.h"
#include "support/vulkan_test.h"

namespace sbn {
namespace {

// Every law of the registry: a law accel.comp has no branch for gives NaN forces and fails.
std::vector<Law> law_list() {
  std::vector<Law> laws;
  for (const LawInfo& l : kLaws) laws.push_back(l.law);
  return laws;
}

class TwinAgreement : public test::VulkanTest, public ::testing::WithParamInterface<std::tuple<Law, uint32_t>> {};

TEST_P(TwinAgreement, OneForceEvaluationAgrees) {
  auto [law, n] = GetParam();
  // Float32 positions on both sides, so only the force arithmetic differs.
  Points x = random_points(n, 7);
  for (auto& p : x) p = glm::dvec3(glm::vec3(p));
  SimParams params;
  params.law = law;
  params.qs = 3.0;
  GpuSimulation gpu(device(), params, x);
  double err = test::relative_force_error(gpu.accelerations(), cpu_accelerations(gpu.positions(), law, params.qs));
  std::printf("[ measure ] law=%s N=%u max relative force error %.3e\n", std::string(law_name(law)).c_str(), n, err);
  EXPECT_LT(err, 1e-5);
}

INSTANTIATE_TEST_SUITE_P(Laws, TwinAgreement,
                         ::testing::Combine(::testing::ValuesIn(law_list()), ::testing::Values(256u, 2048u)),
                         [](const auto& info) {
                           std::string law(law_name(std::get<0>(info.param)));
                           for (auto& c : law) c = c == '-' ? '_' : c;
                           return law + "_N" + std::to_string(std::get<1>(info.param));
                         });

// The all-pairs pass split over dispatches (as above MAX_J_PER_DISPATCH pair terms, forced
// here with 64-term dispatches, so 256 points take 4) gives the same bits as one dispatch:
// forces at the start and positions after 20 iterations, for every law.
class GpuSplit : public test::VulkanTest {};

TEST_F(GpuSplit, SplitPassChangesNoBit) {
  for (Law law : {Law::InverseSquare, Law::Cosine, Law::CosineAll, Law::Chord}) {
    SimParams params;
    params.law = law;
    params.qs = 3.0;
    params.tolerance = 0;
    Points start = random_points(250, 11);  // not a multiple of the dispatch size
    GpuSimulation whole(device(), params, start, 8), split(device(), params, start, 8, Summation::BlockedKahan, 64);
    EXPECT_EQ(whole.accelerations(), split.accelerations()) << law_name(law);
    whole.run(20);
    split.run(20);
    EXPECT_EQ(whole.positions(), split.positions()) << law_name(law);
  }
  SimParams params;
  EXPECT_THROW(GpuSimulation(device(), params, random_points(64, 1), 8, Summation::BlockedKahan, 48), std::logic_error);
}

class TwinRun : public test::VulkanTest {};

TEST_F(TwinRun, FullRunReachesTheSameEnergy) {
  for (uint32_t n : {64u, 256u}) {
    SimParams params;  // defaults, converge or 4000 iterations
    params.tolerance = 1e-6;
    const uint32_t iterations = 4000;
    Points start = random_points(n, 3);
    GpuSimulation gpu(device(), params, start);
    gpu.run(iterations);
    CpuSimulation cpu(params, start);
    cpu.run(iterations);
    double eg = energy(gpu.positions()), ec = energy(cpu.positions());
    std::printf("[ measure ] N=%u energy gpu %.6e cpu twin %.6e relative difference %.2e\n", n, eg, ec,
                std::abs(eg - ec) / ec);
    EXPECT_LT(std::abs(eg - ec) / ec, 1e-3);
  }
}

}  // namespace
}  // namespace sbn
