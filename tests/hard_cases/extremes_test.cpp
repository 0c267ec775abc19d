// Extreme parameters and long runs: no NaN or Inf, unit norms, no energy creep once converged.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "hard_cases.h"
#include "metrics/energy.h"
#include "sets/basic_sets.h"
#include "simulation/cpu_twin.h"
#include "simulation/gpu_simulation.h"
#include "support/vulkan_test.h"

namespace sbn {
namespace {

std::string law_label(Law law) {
  std::string s(law_name(law));
  for (auto& c : s) c = c == '-' ? '_' : c;
  return s;
}

class Extremes : public test::VulkanTest, public ::testing::WithParamInterface<Law> {};

bool finite(const std::vector<glm::dvec3>& v) {
  for (const auto& a : v)
    if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(a.z)) return false;
  return true;
}

TEST_P(Extremes, TinyAndHugeChargeAndTimeStep) {
  struct P {
    double qs, dt;
  };
  // qs up to kMaxQs = 1e15 (qs^2 = 1e30 is still a float); dt across validate()'s range.
  for (P c : {P{1e-9, 1e-3}, P{1e-3, 1e-3}, P{1e4, 1e-3}, P{1e15, 1e-3}, P{10, 1e-12}, P{10, 1e-7}, P{10, 1.0},
              P{10, 1e6}, P{1e15, 1e-12}, P{1e15, 1e6}}) {
    SimParams p;
    p.law = GetParam();
    p.qs = c.qs;
    p.dt = c.dt;
    p.tolerance = 1e-7;
    Points start = random_points(64, 3);
    GpuSimulation g(device(), p, start);
    RunResult rg = g.run(300);
    CpuSimulation t(p, start);
    RunResult rc = t.run(300);
    double ng, nc;
    bool okg = hard::all_finite_unit(g.positions(), 1e-6, &ng), okc = hard::all_finite_unit(t.positions(), 1e-12, &nc);
    std::printf(
        "[ measure ] law=%s qs=%g dt=%g: gpu %u iterations (%s), last step %.2e, max||x|-1| %.1e; cpu %u (%s)\n",
        std::string(law_name(p.law)).c_str(), c.qs, c.dt, rg.iterations,
        std::string(stop_reason_name(rg.reason)).c_str(), rg.last_max_step, ng, rc.iterations,
        std::string(stop_reason_name(rc.reason)).c_str());
    EXPECT_TRUE(okg) << "qs " << c.qs << " dt " << c.dt;
    EXPECT_TRUE(okc) << "qs " << c.qs << " dt " << c.dt;
    EXPECT_TRUE(finite(g.accelerations()));
    EXPECT_TRUE(finite(t.accelerations()));
    EXPECT_TRUE(std::isfinite(rg.last_max_step) && rg.last_max_step <= p.max_step * (1 + 1e-6));
    EXPECT_TRUE(std::isfinite(rc.last_max_step) && rc.last_max_step <= p.max_step * (1 + 1e-12));
  }
}

TEST_P(Extremes, ParametersOutsideTheFloatRangeAreRefused) {
  SimParams p;
  p.law = GetParam();
  for (double qs : {2e15, double(INFINITY), double(NAN), -1.0}) {
    p.qs = qs;
    EXPECT_THROW(validate(p, 64), std::invalid_argument) << qs;
  }
  p.qs = 0;
  for (double dt : {1e-13, 2e6, 0.0, double(NAN)}) {
    p.dt = dt;
    EXPECT_THROW(validate(p, 64), std::invalid_argument) << dt;
  }
}

TEST_P(Extremes, N16384InFloat32) {
  SimParams p;
  p.law = GetParam();
  Points start = random_points(16384, 5);
  GpuSimulation g(device(), p, start);
  RunResult r = g.run(3);
  double worst;
  EXPECT_EQ(r.iterations, 3u);
  EXPECT_TRUE(hard::all_finite_unit(g.positions(), 1e-6, &worst));
  EXPECT_TRUE(finite(g.accelerations()));
  std::printf("[ measure ] law=%s N=16384: 3 iterations in %.2f s device time, max||x|-1| %.1e, last step %.2e\n",
              std::string(law_name(p.law)).c_str(), r.device_seconds, worst, r.last_max_step);
}

// 100k iterations at N = 28 (a size where every seed tried converges with the defaults): the
// norms stay 1 and, once converged, the energy never rises by more than float32 noise.
TEST_P(Extremes, HundredThousandIterations) {
  const uint32_t n = 28, every = 10000;
  SimParams p;
  p.law = GetParam();
  p.tolerance = 0.0;  // never stop: all 100k iterations run
  GpuSimulation g(device(), p, random_points(n, 1));
  CpuSimulation c(p, random_points(n, 1));
  double g_first = 0, c_first = 0, g_rise = -INFINITY, c_rise = -INFINITY, g_norm = 0, c_norm = 0;
  uint32_t total_g = 0, total_c = 0;
  for (uint32_t it = every; it <= 100000; it += every) {
    total_g += g.run(every).iterations;
    total_c += c.run(every).iterations;
    Points xg = g.positions(), xc = c.positions();
    double ng, nc;
    ASSERT_TRUE(hard::all_finite_unit(xg, 1e-6, &ng)) << it;
    ASSERT_TRUE(hard::all_finite_unit(xc, 1e-12, &nc)) << it;
    g_norm = std::max(g_norm, ng), c_norm = std::max(c_norm, nc);
    double eg = energy(xg), ec = energy(xc);
    if (it == every) {
      g_first = eg, c_first = ec;  // converged by then (about 1000 iterations)
    } else {
      g_rise = std::max(g_rise, (eg - g_first) / g_first);
      c_rise = std::max(c_rise, (ec - c_first) / c_first);
    }
  }
  std::printf(
      "[ measure ] law=%s N=%u, 100k iterations: largest rise of E after 10k: gpu %.2e, cpu %.2e (relative); "
      "max||x|-1| gpu %.1e cpu %.1e\n",
      std::string(law_name(p.law)).c_str(), n, g_rise, c_rise, g_norm, c_norm);
  EXPECT_EQ(total_g, 100000u);
  EXPECT_EQ(total_c, 100000u);
  EXPECT_LT(g_rise, 1e-8);   // float32 positions wobble at their resolution
  EXPECT_LT(c_rise, 1e-13);  // double: flat
}

INSTANTIATE_TEST_SUITE_P(Laws, Extremes, ::testing::Values(Law::InverseSquare, Law::Cosine),
                         [](const auto& info) { return law_label(info.param); });

}  // namespace
}  // namespace sbn
