// Known optima of sum 1/theta (what the inverse-square law minimises) for tiny N, on the
// device (float32) and on the double-precision twin, with the defaults (N < 16: qs = 30 and
// the antipode rounding, docs/numerics.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "hard_cases.h"
#include "sets/basic_sets.h"
#include "simulation/cpu_twin.h"
#include "simulation/gpu_simulation.h"
#include "support/vulkan_test.h"

namespace sbn {
namespace {

// Device runs stop at 2e-8 rad per iteration (float32 cannot move a point much less than
// that) or 6000 iterations; twin runs at 1e-9 or 20000.
constexpr double kGpuDotTol = 1e-5, kCpuDotTol = 1e-6;

Points run_gpu(const Device& device, const Points& start, RunResult* r = nullptr) {
  SimParams p;
  p.tolerance = 2e-8;
  GpuSimulation sim(device, p, start);
  RunResult rr = sim.run(6000);
  if (r) *r = rr;
  return sim.positions();
}

Points run_cpu(const Points& start, RunResult* r = nullptr) {
  SimParams p;
  p.tolerance = 1e-9;
  CpuSimulation sim(p, start);
  RunResult rr = sim.run(20000);
  if (r) *r = rr;
  return sim.positions();
}

struct Case {
  uint32_t n;
  std::vector<uint64_t> seeds;  // random starts that reach the global optimum
  const char* name;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name << ", N = " << c.n; }

class KnownOptima : public test::VulkanTest, public ::testing::WithParamInterface<Case> {};

TEST_P(KnownOptima, DeviceAndTwinReachThePairDots) {
  const Case& c = GetParam();
  for (uint64_t seed : c.seeds) {
    RunResult rg, rc;
    Points g = run_gpu(device(), random_points(c.n, seed), &rg);
    Points x = run_cpu(random_points(c.n, seed), &rc);
    double eg = hard::dot_error(g), ec = hard::dot_error(x);
    std::printf(
        "[ measure ] %s N=%u seed %llu: max |dot - ideal| gpu %.2e (%u iterations, %s) cpu twin %.2e (%u, %s)\n",
        c.name, c.n, (unsigned long long)seed, eg, rg.iterations, std::string(stop_reason_name(rg.reason)).c_str(), ec,
        rc.iterations, std::string(stop_reason_name(rc.reason)).c_str());
    EXPECT_LT(eg, kGpuDotTol) << "seed " << seed;
    EXPECT_LT(ec, kCpuDotTol) << "seed " << seed;
    EXPECT_TRUE(hard::all_finite_unit(g, 1e-6));
    EXPECT_TRUE(hard::all_finite_unit(x, 1e-12));
  }
}

INSTANTIATE_TEST_SUITE_P(TinyN, KnownOptima,
                         ::testing::Values(Case{2, {1, 2, 3}, "antipodal"}, Case{3, {1, 2, 3}, "great-circle triangle"},
                                           Case{4, {3, 5, 6}, "tetrahedron"},
                                           Case{5, {1, 2, 3}, "triangular bipyramid"}, Case{6, {1, 2, 3}, "octahedron"},
                                           Case{12, {1, 2, 3}, "icosahedron"}),
                         [](const auto& info) {
                           std::string name = "N";
                           name += std::to_string(info.param.n);  // (GCC 12 warns on "N" + string)
                           return name;
                         });

class TinyN : public test::VulkanTest {};

// N = 5: the triangular bipyramid (sum 1/theta = 17.5/pi = 5.5704), not the square pyramid
// (5.6000 at its best apex angle): the model picks the bipyramid from every start tried.
TEST_F(TinyN, FivePointsEndAsTheBipyramidNotTheSquarePyramid) {
  for (uint64_t seed : {4u, 5u, 6u, 7u}) {
    Points x = run_cpu(random_points(5, seed));
    EXPECT_NEAR(hard::inverse_theta_energy(x), 17.5 / std::numbers::pi, 1e-9) << "seed " << seed;
    EXPECT_LT(hard::dot_error(x), kCpuDotTol) << "seed " << seed;
  }
}

// N = 4 has a second, local minimum in this model: the square on a great circle (two
// orthogonal antipodal pairs, sum 1/theta = 10/pi = 3.1831 against the tetrahedron's
// 6/acos(-1/3) = 3.1404). The kink of 1/theta at the antipode (d theta / dr = -1 in every
// direction) holds it: breaking a pair costs first order, what the others gain is second
// order. Random seeds 1, 2 and 4 end there (about 1 start in 5, docs/numerics.md).
TEST_F(TinyN, FourPointsHaveASecondMinimumTheSquare) {
  std::vector<double> square = {-1, -1, 0, 0, 0, 0};
  Points x = run_cpu(random_points(4, 1));
  Points g = run_gpu(device(), random_points(4, 1));
  std::vector<double> dx = hard::pair_dots(x), dg = hard::pair_dots(g);
  for (int k = 0; k < 6; ++k) {
    EXPECT_NEAR(dx[k], square[k], kCpuDotTol);
    EXPECT_NEAR(dg[k], square[k], kGpuDotTol);
  }
  EXPECT_NEAR(hard::inverse_theta_energy(x), 10.0 / std::numbers::pi, 1e-8);  // first order in the residual
  // A square pushed 1e-2 rad out of its plane returns to it: a minimum, not a saddle.
  Points pushed = {{1, 0, 0.01}, {0, 1, -0.01}, {-1, 0, 0.01}, {0, -1, -0.01}};
  for (auto& p : pushed) p = glm::normalize(p);
  Points back = run_cpu(pushed);
  std::vector<double> db = hard::pair_dots(back);
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(db[k], square[k], kCpuDotTol);
}

// Without the antipode rounding and with the N >= 16 charge formula (qs = 320 at N = 4), the
// octahedron's antipodal pairs do not settle: the run ends at the iteration limit, moving
// D per iteration. With the tiny-N defaults it converges.
TEST_F(TinyN, OldDefaultsChatterAtTheClampNewOnesConverge) {
  SimParams old;
  old.qs = large_n_qs(6);
  old.antipode_radius = 0.0;
  old.tolerance = 1e-7;
  CpuSimulation a(old, random_points(6, 1));
  RunResult ra = a.run(6000);
  SimParams now;
  now.tolerance = 1e-7;
  CpuSimulation b(now, random_points(6, 1));
  RunResult rb = b.run(6000);
  std::printf(
      "[ measure ] N=6 seed 1: qs %.1f, no rounding: %s, last step %.2e, dot error %.2e; defaults (qs %.0f, "
      "radius %.1e): %s after %u iterations, dot error %.2e\n",
      old.qs, std::string(stop_reason_name(ra.reason)).c_str(), ra.last_max_step, hard::dot_error(a.positions()),
      b.qs(), b.antipode(), std::string(stop_reason_name(rb.reason)).c_str(), rb.iterations,
      hard::dot_error(b.positions()));
  EXPECT_EQ(ra.reason, StopReason::IterationLimit);
  EXPECT_GT(ra.last_max_step, 1e-4);
  EXPECT_EQ(rb.reason, StopReason::Converged);
  EXPECT_LT(hard::dot_error(b.positions()), 1e-5);
}

}  // namespace
}  // namespace sbn
