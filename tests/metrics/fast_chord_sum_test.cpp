// The near-linear pair sum of eq. 4 (simulation/fast_chord_sum) against the exact one, and the
// descent on it (simulation/fast_energy_descent).
#include <gtest/gtest.h>

#include <omp.h>
#include "support/soa.h"

#include <cmath>
#include <stdexcept>

#include "metrics/energy.h"
#include "sets/basic_sets.h"
#include "simulation/chord_sum.h"
#include "simulation/energy_descent.h"
#include "simulation/fast_chord_sum.h"
#include "simulation/fast_energy_descent.h"

namespace sbn {
namespace {

struct Error {
  double sum, tangent;  // relative sum error; rms tangential gradient error over rms |gradient|
};

Error error_of(const Points& pts, const FastChordSettings& fs) {
  Soa p = test::to_soa(pts), ge(pts.size()), gf(pts.size());
  double se = chord_sum_and_gradient(p, ge);
  double sf = FastChordSum(p, fs).sum_and_gradient(p, gf);
  double t2 = 0, g2 = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    glm::dvec3 u = pts[i], d(gf.x[i] - ge.x[i], gf.y[i] - ge.y[i], gf.z[i] - ge.z[i]), g(ge.x[i], ge.y[i], ge.z[i]);
    d -= glm::dot(d, u) * u;
    t2 += glm::dot(d, d), g2 += glm::dot(g, g);
  }
  return {std::abs(sf - se) / se, std::sqrt(t2 / g2)};
}

TEST(FastChordSum, IsExactWhenEveryPairIsNear) {
  // 300 points, leaves of 64: every far pair of cells has fewer point pairs than node pairs,
  // so all pairs are summed exactly.
  Points pts = random_points(300, 4);
  Error e = error_of(pts, {8, 0.7, 64});
  EXPECT_LT(e.sum, 1e-13);
  EXPECT_LT(e.tangent, 1e-13);
}

TEST(FastChordSum, ErrorFallsWithTheNodeCount) {
  // At N = 6000 cells of side 1/4 hold ~60 points: with up to 5 nodes per axis their pairs go
  // through the interpolation.
  Points pts = random_points(6000, 5);
  Soa p = test::to_soa(pts);
  for (uint32_t q : {3u, 4u, 5u}) EXPECT_GT(FastChordSum(p, {q, 0.9, 32}).stats().far_pairs, 1000u) << q;
  Error coarse = error_of(pts, {3, 0.9, 32}), mid = error_of(pts, {4, 0.9, 32}), fine = error_of(pts, {5, 0.9, 32});
  EXPECT_LT(fine.tangent, 1e-3);
  EXPECT_LT(fine.sum, 2e-6);
  EXPECT_LT(mid.tangent, coarse.tangent / 2);
  EXPECT_LT(fine.tangent, mid.tangent / 2);
  EXPECT_LT(fine.sum, coarse.sum);
}

// sum_ij |x_i - x_j| over ordered pairs in long double: a reference for double sums.
long double reference_sum(const Soa& p) {
  long double s = 0;
  for (size_t i = 0; i < p.x.size(); ++i) {
    long double row = 0;
    for (size_t j = i + 1; j < p.x.size(); ++j) {
      long double dx = (long double)p.x[i] - p.x[j], dy = (long double)p.y[i] - p.y[j],
                  dz = (long double)p.z[i] - p.z[j];
      row += std::sqrt(dx * dx + dy * dy + dz * dz);
    }
    s += row;
  }
  return 2 * s;
}

TEST(FastChordSum, AllNearSumIsAsAccurateAsTheExactOne) {
  // E^2 = 4/3 - S / N^2 keeps only ~1e-6 of S at N = 4096, so a descent sees the sum's
  // rounding magnified 1e6 times: S must be as good as double allows (the exact sum is within
  // 1e-16 relative). With 16 nodes and small leaves every pair is near, so any error here is
  // accumulation: uncompensated chunk sums were 3e-16 to 1e-15 off here.
  for (uint64_t seed : {1, 2, 3}) {
    Soa p = test::to_soa(random_points(2048, seed)), g(2048);
    const long double ref = reference_sum(p);
    EXPECT_LT(std::abs((long double)chord_sum_and_gradient(p, g) - ref) / ref, 2e-16) << seed;
    for (uint32_t leaf : {1u, 2u, 4u}) {
      FastChordSum sum(p, {16, 0.9, leaf});
      ASSERT_EQ(sum.stats().far_pairs, 0u);
      EXPECT_LT(std::abs((long double)sum.sum_and_gradient(p, g) - ref) / ref, 2e-16) << seed << " leaf " << leaf;
    }
  }
}

TEST(FastChordSum, GradientIsThatOfTheApproximateSum) {
  // With the structure fixed, moving one point along a tangent changes the approximate sum by
  // its gradient (the line search relies on it).
  Points pts = random_points(6000, 6);
  Soa p = test::to_soa(pts), g(pts.size()), scratch(pts.size());
  FastChordSum sum(p, {5, 0.9, 32});
  ASSERT_GT(sum.stats().far_pairs, 1000u);
  sum.sum_and_gradient(p, g);
  for (size_t i : {size_t(3), size_t(700), size_t(5999)}) {
    glm::dvec3 u = pts[i], t = glm::normalize(glm::cross(u, glm::dvec3(0.3, -0.5, 0.8)));
    const double h = 1e-5;
    auto at = [&](double s) {
      Soa q = p;
      glm::dvec3 v = glm::normalize(u + s * t);
      q.x[i] = v.x, q.y[i] = v.y, q.z[i] = v.z;
      return sum.sum_and_gradient(q, scratch);
    };
    double fd = (at(h) - at(-h)) / (2 * h), an = g.x[i] * t.x + g.y[i] * t.y + g.z[i] * t.z;
    EXPECT_NEAR(fd, an, 1e-5 * std::abs(an) + 1e-6) << "point " << i;
  }
}

TEST(FastChordSum, SameBytesForAnyThreadCount) {
  Points pts = random_points(5000, 7);
  Soa p = test::to_soa(pts), a(pts.size()), b(pts.size());
  FastChordSum sum(p, {6, 0.7, 16});
  int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  double sa = sum.sum_and_gradient(p, a);
  omp_set_num_threads(3);
  double sb = sum.sum_and_gradient(p, b);
  omp_set_num_threads(threads);
  EXPECT_EQ(sa, sb);
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.z, b.z);
}

TEST(FastChordSum, RefusesBadSettingsAndSizes) {
  Soa p = test::to_soa(random_points(100, 1)), g(100), small(50);
  EXPECT_THROW(FastChordSum(p, {1, 0.7, 8}), std::invalid_argument);
  EXPECT_THROW(FastChordSum(p, {17, 0.7, 8}), std::invalid_argument);
  EXPECT_THROW(FastChordSum(p, {8, 1.0, 8}), std::invalid_argument);
  EXPECT_THROW(FastChordSum(p, {8, 0.7, 0}), std::invalid_argument);
  FastChordSum sum(p, {8, 0.7, 8});
  EXPECT_THROW(sum.sum_and_gradient(small, g), std::invalid_argument);
}

TEST(FastEnergyDescent, DescendsWithRebuildsAndChecksExactly) {
  // 30 iterations from a random start at N = 6000 with 6 nodes per axis (far pairs in use):
  // the structure is rebuilt as the points move, the energy falls, the reported energy is the
  // exact one, and the approximate sum agrees with it.
  Points start = random_points(6000, 3);
  FastDescentSettings s;
  s.sum = {6, 0.9, 32};
  s.descent.max_iterations = 30;
  FastDescentResult r = descend_energy_fast(start, s);
  EXPECT_GE(r.builds, 2u) << r.stop;
  EXPECT_EQ(r.iterations, 30u) << r.stop;
  EXPECT_EQ(r.energy_after, energy(r.points));
  // E^2 = 4/3 - S / N^2 magnifies the sum's error (6 nodes: ~5e-7) about 10^5 times here.
  EXPECT_NEAR(r.approx_energy_after, r.energy_after, 0.15 * r.energy_after);
  EXPECT_LT(r.energy_after, 0.1 * energy(start));
  for (const auto& p : r.points) EXPECT_NEAR(glm::length(p), 1.0, 1e-15);
}

}  // namespace
}  // namespace sbn
