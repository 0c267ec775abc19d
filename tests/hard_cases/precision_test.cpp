// Float32 precision: the angle of a close pair (atan2 with the exact-difference cross
// product against acos of the dot product), and the blocked + Kahan force sum against a
// plain running sum, both against double references.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "hard_cases.h"
#include "sets/basic_sets.h"
#include "simulation/cpu_twin.h"
#include "simulation/gpu_simulation.h"
#include "support/vulkan_test.h"

namespace sbn {
namespace {

// Worst relative angle error of each formula over 200 random float32 pairs at theta.
hard::AngleErrors worst_angle_errors(double theta) {
  hard::AngleErrors worst{theta, 0, 0, 0};
  Points base = random_points(200, 17), dirs = random_points(200, 18);
  for (size_t k = 0; k < base.size(); ++k) {
    glm::dvec3 t = glm::normalize(glm::cross(base[k], dirs[k]));
    glm::vec3 a(base[k]), b(std::cos(theta) * base[k] + std::sin(theta) * t);
    hard::AngleErrors e = hard::angles(a, b);
    worst.acos_dot = std::max(worst.acos_dot, std::abs(e.acos_dot - e.reference) / e.reference);
    worst.atan2_plain = std::max(worst.atan2_plain, std::abs(e.atan2_plain - e.reference) / e.reference);
    worst.atan2_exact = std::max(worst.atan2_exact, std::abs(e.atan2_exact - e.reference) / e.reference);
  }
  return worst;
}

TEST(AnglePrecision, ExactDifferenceAtan2KeepsCloseAngles) {
  std::printf(
      "[ measure ] theta    acos(dot)  atan2(|x_j x x_i|)  atan2(|(x_j-x_i) x x_i|)   (worst relative error)\n");
  for (double theta : {1e-2, 1e-3, 1e-4, 1e-5, 1e-6}) {
    hard::AngleErrors w = worst_angle_errors(theta);
    std::printf("[ measure ] %.0e  %9.2e  %18.2e  %24.2e\n", theta, w.acos_dot, w.atan2_plain, w.atan2_exact);
    EXPECT_LT(w.atan2_exact, 1e-6) << theta;
    if (theta <= 1e-3) {
      EXPECT_GT(w.acos_dot, 100 * w.atan2_exact) << theta;
    }
    if (theta <= 1e-4) {
      EXPECT_GT(w.acos_dot, 0.1) << theta;  // acos(dot) has lost the angle
    }
  }
}

class DeviceAngle : public test::VulkanTest {};

// The same on lavapipe, end to end: N = 2 at a small angle, |a| = qs^2 / theta^2 against the
// double value for the float32 positions the device holds.
TEST_F(DeviceAngle, CloseLonePairForceOnTheDevice) {
  for (double theta : {1e-3, 1e-4, 1e-5, 3e-6}) {
    glm::dvec3 a = glm::normalize(glm::dvec3(0.6, -0.48, 0.64)), t = glm::normalize(glm::cross(a, {0, 0, 1}));
    Points x = {a, std::cos(theta) * a + std::sin(theta) * t};
    SimParams p;
    p.qs = 1e-3;  // far below the acceleration cap
    GpuSimulation g(device(), p, x);
    Points xf = g.positions();  // float32
    auto ref = cpu_accelerations(xf, Law::InverseSquare, p.qs, INFINITY, g.antipode());
    double err = hard::relative_force_error(g.accelerations(), ref);
    std::printf("[ measure ] device, pair at theta %.0e: |a_gpu - a_cpu| / |a_cpu| = %.2e\n", theta, err);
    EXPECT_LT(err, 2e-6) << theta;
  }
}

class SummationAccuracy : public test::VulkanTest, public ::testing::WithParamInterface<std::tuple<Law, uint32_t>> {};

// max |a_gpu - a_cpu| / max |a_cpu| on the same float32 positions, for the plain running
// sum, blocked sums and the default blocked + Kahan sum (larger N: hard_cases_probe sum).
TEST_P(SummationAccuracy, BlockedKahanBeatsThePlainSum) {
  auto [law, n] = GetParam();
  Points x = random_points(n, 7);
  for (auto& p : x) p = glm::dvec3(glm::vec3(p));
  SimParams params;
  params.law = law;
  params.qs = 3.0;
  std::vector<glm::dvec3> ref;
  double err[3];
  for (Summation s : {Summation::BlockedKahan, Summation::Plain, Summation::Blocked}) {
    GpuSimulation g(device(), params, x, 64, s);
    if (ref.empty()) ref = cpu_accelerations(g.positions(), law, params.qs);
    err[uint32_t(s)] = hard::relative_force_error(g.accelerations(), ref);
  }
  std::printf("[ measure ] law=%s N=%u: plain %.2e, blocked %.2e, blocked+Kahan %.2e\n",
              std::string(law_name(law)).c_str(), n, err[1], err[2], err[0]);
  EXPECT_LT(err[0], law == Law::InverseSquare ? 2e-6 : 1e-5);
  EXPECT_LE(err[0], err[1]);
}

INSTANTIATE_TEST_SUITE_P(Laws, SummationAccuracy,
                         ::testing::Combine(::testing::Values(Law::InverseSquare, Law::Cosine),
                                            ::testing::Values(1024u, 4096u)),
                         [](const auto& info) {
                           std::string law(law_name(std::get<0>(info.param)));
                           for (auto& c : law) c = c == '-' ? '_' : c;
                           return law + "_N" + std::to_string(std::get<1>(info.param));
                         });

}  // namespace
}  // namespace sbn
