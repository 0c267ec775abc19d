// Degenerate starts: coincident points, duplicated pairs, antipodal pairs, one great circle,
// points closer than float32 resolves, and inputs that must be refused (prepare_start).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <stdexcept>

#include "hard_cases.h"
#include "metrics/energy.h"
#include "sets/basic_sets.h"
#include "simulation/cpu_twin.h"
#include "simulation/gpu_simulation.h"
#include "simulation/start.h"
#include "support/vulkan_test.h"

namespace sbn {
namespace {

double min_separation(const Points& x) {
  double best = INFINITY;
  for (size_t i = 0; i < x.size(); ++i)
    for (size_t j = i + 1; j < x.size(); ++j) best = std::min(best, glm::length(x[i] - x[j]));
  return best;
}

bool same_bits(const Points& a, const Points& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(a[0])) == 0;
}

Points circle(uint32_t n, const glm::dvec3& u, const glm::dvec3& v) {
  Points x(n);
  for (uint32_t i = 0; i < n; ++i) {
    double phi = 2.0 * std::numbers::pi * (i + 0.25) / n;
    x[i] = glm::normalize(std::cos(phi) * u + std::sin(phi) * v);
  }
  return x;
}

// ---- prepare_start on its own ----

TEST(PrepareStart, OrdinaryStartsPassUnchanged) {
  for (uint32_t n : {2u, 3u, 64u, 4096u}) {
    Points x = random_points(n, 11);
    StartReport r;
    EXPECT_TRUE(same_bits(prepare_start(x, &r), x)) << n;
    EXPECT_FALSE(r.changed());
  }
  // Exactly antipodal pairs have a zero cross product too, but they are not degenerate:
  // their mutual force is zero by symmetry and the other points move them.
  Points x = fibonacci_points(16);
  for (uint32_t i = 0; i < 16; ++i) x.push_back(-x[i]);
  StartReport r;
  EXPECT_TRUE(same_bits(prepare_start(x, &r), x));
  EXPECT_EQ(r.close_points, 0u);
  // A great-circle triangle is the N = 3 optimum: the great-circle check starts at N = 4.
  Points tri = circle(3, {1, 0, 0}, {0, 1, 0});
  EXPECT_TRUE(same_bits(prepare_start(tri, &r), tri));
}

TEST(PrepareStart, JitterIsDeterministicAndSmall) {
  Points x(40, glm::dvec3(0, 0, 1));
  StartReport r;
  Points a = prepare_start(x, &r), b = prepare_start(x);
  EXPECT_TRUE(same_bits(a, b));
  EXPECT_EQ(r.close_points, 40u);
  EXPECT_EQ(r.jittered, 40u);
  EXPECT_EQ(r.rounds, 1u);
  EXPECT_DOUBLE_EQ(r.jitter, start_jitter(40));
  for (const auto& p : a) {
    EXPECT_NEAR(glm::length(p), 1.0, 1e-15);
    EXPECT_LE(glm::length(p - x[0]), r.jitter * 1.000001);
  }
  EXPECT_GT(min_separation(a), kStartResolution);
  std::printf("[ measure ] 40 coincident points: %s, min chord after %.2e\n", describe(r).c_str(), min_separation(a));
}

TEST(PrepareStart, ManyCoincidentPointsStayFast) {
  // 20000 copies of one point: the grid search stops at each point's first close neighbour.
  Points x(20000, glm::normalize(glm::dvec3(0.3, -0.5, 0.8)));
  StartReport r;
  Points a = prepare_start(x, &r);
  EXPECT_EQ(r.close_points, 20000u);
  EXPECT_LE(r.rounds, 4u);
  EXPECT_GT(min_separation(Points(a.begin(), a.begin() + 2000)), kStartResolution);
}

TEST(PrepareStart, RefusesWhatCannotBeAStart) {
  EXPECT_THROW(prepare_start(Points{{0, 0, 1}}), std::invalid_argument);
  EXPECT_THROW(prepare_start(Points{{0, 0, 1}, {NAN, 0, 1}}), std::invalid_argument);
  EXPECT_THROW(prepare_start(Points{{0, 0, 1}, {INFINITY, 0, 0}}), std::invalid_argument);
  EXPECT_THROW(prepare_start(Points{{0, 0, 1}, {0, 0, 0}}), std::invalid_argument);
  // Off-unit vectors are renormalised.
  Points p = prepare_start(Points{{0, 0, 2}, {3, 0, 0}});
  EXPECT_EQ(p[0], glm::dvec3(0, 0, 1));
  EXPECT_EQ(p[1], glm::dvec3(1, 0, 0));
}

TEST(PrepareStart, GreatCircleStartsAreJitteredWhole) {
  for (auto [u, v] : {std::pair{glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0)},
                      std::pair{glm::normalize(glm::dvec3(1, 2, 3)), glm::normalize(glm::dvec3(3, 0, -1))}}) {
    Points x = circle(24, u, v);
    for (auto& p : x) p = glm::dvec3(glm::vec3(p));  // float32 positions: off the plane by ~1e-8
    StartReport r;
    Points a = prepare_start(x, &r);
    EXPECT_TRUE(r.great_circle);
    EXPECT_EQ(r.jittered, 24u);
    EXPECT_EQ(r.rounds, 1u);
  }
  // 1e-4 off the circle is not degenerate: the dynamics leaves it by itself.
  Points y = circle(24, {1, 0, 0}, {0, 1, 0});
  y[5] = glm::normalize(y[5] + glm::dvec3(0, 0, 1e-4));
  StartReport r;
  EXPECT_TRUE(same_bits(prepare_start(y, &r), y));
  EXPECT_FALSE(r.great_circle);
}

// ---- whole runs from degenerate starts, both engines ----

struct Outcome {
  Points x;
  RunResult r;
  StartReport start;
};

class DegenerateStarts : public test::VulkanTest, public ::testing::WithParamInterface<Law> {
 protected:
  Outcome gpu(const Points& start, uint32_t iterations, double tolerance = 1e-6) {
    SimParams p;
    p.law = GetParam();
    p.tolerance = tolerance;
    GpuSimulation sim(device(), p, start);
    Outcome o;
    o.r = sim.run(iterations);
    o.x = sim.positions();
    o.start = sim.start_report();
    return o;
  }
  Outcome cpu(const Points& start, uint32_t iterations, double tolerance = 1e-6) {
    SimParams p;
    p.law = GetParam();
    p.tolerance = tolerance;
    CpuSimulation sim(p, start);
    Outcome o;
    o.r = sim.run(iterations);
    o.x = sim.positions();
    o.start = sim.start_report();
    return o;
  }
  // Finite, unit, no two points closer than `sep`, energy within `slack` of a regular run.
  void expect_spread(const Outcome& o, double sep, double reference_energy, double slack, const char* what) {
    EXPECT_TRUE(hard::all_finite_unit(o.x, 1e-6)) << what;
    double e = energy(o.x), s = min_separation(o.x);
    std::printf("[ measure ] %s law=%s: %s; %u iterations (%s), min chord %.3f, E %.6e (regular start %.6e)\n", what,
                std::string(law_name(GetParam())).c_str(), describe(o.start).c_str(), o.r.iterations,
                std::string(stop_reason_name(o.r.reason)).c_str(), s, e, reference_energy);
    EXPECT_GT(s, sep) << what;
    EXPECT_LT(e, reference_energy * (1.0 + slack)) << what;
  }
};

TEST_P(DegenerateStarts, AllPointsAtOneSpot) {
  const uint32_t n = 32;
  Points start(n, glm::normalize(glm::dvec3(1, 1, 1)));
  double ref = energy(cpu(random_points(n, 1), 4000).x);
  Outcome g = gpu(start, 4000), c = cpu(start, 4000);
  EXPECT_EQ(g.start.close_points, n);
  expect_spread(g, 0.2, ref, 0.02, "gpu, 32 points at one spot");
  expect_spread(c, 0.2, ref, 0.02, "cpu, 32 points at one spot");
}

TEST_P(DegenerateStarts, DuplicatedPairs) {
  Points start = fibonacci_points(32);
  for (uint32_t i = 0; i < 32; ++i) start.push_back(start[i]);
  double ref = energy(cpu(random_points(64, 1), 4000).x);
  Outcome g = gpu(start, 4000), c = cpu(start, 4000);
  EXPECT_EQ(g.start.close_points, 64u);
  expect_spread(g, 0.15, ref, 0.01, "gpu, 32 duplicated pairs");
  expect_spread(c, 0.15, ref, 0.01, "cpu, 32 duplicated pairs");
}

TEST_P(DegenerateStarts, ExactlyAntipodalPairs) {
  Points start = fibonacci_points(32);
  for (uint32_t i = 0; i < 32; ++i) start.push_back(-start[i]);
  double ref = energy(cpu(random_points(64, 1), 4000).x);
  Outcome g = gpu(start, 4000), c = cpu(start, 4000);
  EXPECT_FALSE(g.start.changed());
  expect_spread(g, 0.15, ref, 0.01, "gpu, 32 antipodal pairs");
  expect_spread(c, 0.15, ref, 0.01, "cpu, 32 antipodal pairs");
}

TEST_P(DegenerateStarts, OneGreatCircle) {
  // On z = 0 every axis is +-z, so without the jitter z stays exactly 0 forever.
  Points start = circle(24, {1, 0, 0}, {0, 1, 0});
  double ref = energy(cpu(random_points(24, 1), 6000).x);
  Outcome g = gpu(start, 6000), c = cpu(start, 6000);
  EXPECT_TRUE(g.start.great_circle);
  expect_spread(g, 0.3, ref, 0.01, "gpu, 24 points on the equator");
  expect_spread(c, 0.3, ref, 0.01, "cpu, 24 points on the equator");
  double zmax = 0;
  for (const auto& p : g.x) zmax = std::max(zmax, std::abs(p.z));
  EXPECT_GT(zmax, 0.5);
}

TEST_P(DegenerateStarts, PointsNearFloat32Resolution) {
  // Pairs 1e-7 rad apart (below kStartResolution: jittered), 3e-6 rad apart (kept: the capped
  // force separates them), and (1, 1e-30, 0) next to (1, 0, 0), which float32 cannot tell apart.
  Points start = fibonacci_points(30);
  auto near = [](const glm::dvec3& p, double theta) {
    glm::dvec3 t = glm::normalize(glm::cross(p, glm::dvec3(0.3, 0.4, 0.5)));
    return glm::normalize(p + theta * t);
  };
  for (int k = 0; k < 5; ++k) start.push_back(near(start[k], 1e-7));
  for (int k = 5; k < 10; ++k) start.push_back(near(start[k], 3e-6));
  start.push_back({1, 0, 0});
  start.push_back({1, 1e-30, 0});
  const uint32_t n = uint32_t(start.size());
  double ref = energy(cpu(random_points(n, 1), 4000).x);
  Outcome g = gpu(start, 4000), c = cpu(start, 4000);
  EXPECT_EQ(g.start.close_points, 12u);
  expect_spread(g, 0.15, ref, 0.01, "gpu, pairs 1e-7 and 3e-6 apart");
  expect_spread(c, 0.15, ref, 0.01, "cpu, pairs 1e-7 and 3e-6 apart");
}

INSTANTIATE_TEST_SUITE_P(Laws, DegenerateStarts, ::testing::Values(Law::InverseSquare, Law::Cosine),
                         [](const auto& info) {
                           std::string law(law_name(info.param));
                           for (auto& ch : law) ch = ch == '-' ? '_' : ch;
                           return law;
                         });

// The twin's force on raw positions (no prepare_start): pairs closer than float32 resolves,
// coincident and antipodal, give finite accelerations.
TEST(RawForces, CoincidentAndNearlyCoincidentPairsStayFinite) {
  Points x = {{1, 0, 0}, {1, 0, 0}, {1, 1e-13, 0}, {-1, 0, 0}, {-1, 1e-13, 0}, {0, 0, 1}};
  for (auto& p : x) p = glm::normalize(p);
  for (Law law : {Law::InverseSquare, Law::Cosine, Law::CosineAll})
    for (const auto& a : cpu_accelerations(x, law, 1e6, 1e30, 1e-3))
      EXPECT_TRUE(std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z));
}

}  // namespace
}  // namespace sbn
