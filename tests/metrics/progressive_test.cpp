// The progressive-table machinery: prefix energies, the weighted pair sum, the prefix
// weights, the elimination orders and the build's prefix quality.
#include <gtest/gtest.h>

#include "support/soa.h"

#include <algorithm>
#include <cmath>

#include "metrics/energy.h"
#include "metrics/prefix_energy.h"
#include "sets/basic_sets.h"
#include "simulation/chord_sum.h"
#include "simulation/progressive_build.h"
#include "simulation/progressive_descent.h"
#include "util/conjectured_optimum.h"

namespace sbn {
namespace {

TEST(PrefixEnergy, EveryPrefixAgreesWithEnergyOfThatPrefix) {
  Points p = random_points(300, 7);
  std::vector<double> e = prefix_energies(p);
  ASSERT_EQ(e.size(), p.size());
  for (size_t k : {2u, 3u, 16u, 17u, 150u, 299u, 300u}) {
    Points prefix(p.begin(), p.begin() + k);
    EXPECT_NEAR(e[k - 1], energy(prefix), 1e-12 * energy(prefix)) << "k = " << k;
  }
}

TEST(PrefixEnergy, RatiosGiveTheWorstAndTheMedianPrefix) {
  std::vector<double> e = prefix_energies(random_points(100, 9));
  PrefixRatios r = prefix_ratios(e, 16);
  ASSERT_EQ(r.ratio.size(), 85u);
  std::vector<double> sorted;
  for (uint32_t k = 16; k <= 100; ++k) {
    EXPECT_EQ(r.ratio[k - 16], e[k - 1] / conjectured_optimum(k));
    sorted.push_back(r.ratio[k - 16]);
  }
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(r.worst, sorted.back());
  EXPECT_EQ(r.ratio[r.worst_k - 16], r.worst);
  EXPECT_EQ(r.median, sorted[42]);
  EXPECT_THROW(prefix_ratios(e, 0), std::invalid_argument);
  EXPECT_THROW(prefix_ratios(e, 101), std::invalid_argument);
}

using test::to_soa;

TEST(WeightedChordSum, UnitWeightsGiveTheUnweightedSumBitForBit) {
  Soa p = to_soa(random_points(300, 3)), g1(300), g2(300);
  double a = chord_sum_and_gradient(p, g1), b = weighted_chord_sum_and_gradient(p, std::vector<double>(300, 1.0), g2);
  EXPECT_EQ(a, b);
  EXPECT_EQ(g1.x, g2.x);
  EXPECT_EQ(g1.z, g2.z);
}

TEST(WeightedChordSum, GradientMatchesFiniteDifferences) {
  const size_t n = 200;
  Soa p = to_soa(random_points(n, 5)), g(n), scratch(n);
  std::vector<double> w(n);
  for (size_t j = 0; j < n; ++j) w[j] = 1.0 / (1.0 + double(j));  // later points weigh less, as in the bake
  weighted_chord_sum_and_gradient(p, w, g);
  for (size_t i : {0u, 1u, 57u, 199u}) {
    const double h = 1e-6;
    Soa plus = p, minus = p;
    plus.y[i] += h, minus.y[i] -= h;
    double fd =
        (weighted_chord_sum_and_gradient(plus, w, scratch) - weighted_chord_sum_and_gradient(minus, w, scratch)) /
        (2 * h);
    EXPECT_NEAR(g.y[i], fd, 1e-6 * std::max(1.0, std::abs(fd))) << "point " << i;
  }
}

TEST(PrefixWeights, ZeroBelowTheFirstPrefixExtraAtPowersOfTwoAndTheFullSet) {
  PrefixWeights pw;
  pw.min_prefix = 16, pw.every_prefix = 1, pw.power_of_two = 0.5, pw.full_set = 0.5;
  std::vector<double> w = prefix_weights(100, pw);
  EXPECT_EQ(w[14], 0.0);                     // k = 15
  EXPECT_EQ(w[15], 5.0);                     // k = 16: 1 + 0.5 x 8
  EXPECT_EQ(w[16], 1.0);                     // k = 17
  EXPECT_EQ(w[63], 17.0);                    // k = 64: 1 + 0.5 x 32
  const double all = 85 + 4 + 8 + 16;        // k = 16..100, plus the extras at 16, 32, 64
  EXPECT_DOUBLE_EQ(w[99], 1.0 + 0.5 * all);  // k = 100: its own 1, plus half of all the prefixes' weight
}

TEST(ProgressiveDescent, LowersTheObjectiveAndKeepsThePointCount) {
  Points start = random_points(128, 11);
  ProgressiveResult r = descend_progressive(start, prefix_weights(128, {}), {});
  EXPECT_EQ(r.points.size(), start.size());
  EXPECT_LT(r.objective_after, 0.5 * r.objective_before);
  EXPECT_THROW(descend_progressive(start, std::vector<double>(128, 0.0), {}), std::invalid_argument);
  EXPECT_THROW(descend_progressive(start, std::vector<double>(5, 1.0), {}), std::invalid_argument);
}

bool same_set(Points a, Points b) {
  auto less = [](const glm::dvec3& u, const glm::dvec3& v) {
    return u.x != v.x ? u.x < v.x : u.y != v.y ? u.y < v.y : u.z < v.z;
  };
  std::sort(a.begin(), a.end(), less);
  std::sort(b.begin(), b.end(), less);
  return a == b;
}

TEST(Elimination, OrdersArePermutationsAndTheHeadStays) {
  Points p = random_points(90, 2);
  EXPECT_TRUE(same_set(order_by_elimination(p), p));
  Points q = p;
  order_tail_by_elimination(q, 40);
  EXPECT_TRUE(std::equal(p.begin(), p.begin() + 40, q.begin()));
  EXPECT_TRUE(same_set(q, p));
  EXPECT_NE(q, p);  // 50 random points are not already in elimination order
}

// The bake's method at N = 256 (measured: every power-of-two prefix within 1.08 of the
// conjectured optimum but k = 16 at 1.06, the worst prefix 1.26, the median 1.15; the
// thresholds leave room for rounding across compilers, not for a broken method).
TEST(ProgressiveBuild, EveryPrefixOf256IsNearTheOptimum) {
  ProgressiveOptions o;
  o.reorder_passes = 1;
  o.weights.power_of_two = 20;
  o.weights.full_set = 0.25;
  o.descent.max_iterations = 500;
  ProgressiveBuild b = build_progressive(256, o);
  ASSERT_EQ(b.points.size(), 256u);
  std::vector<double> e = prefix_energies(b.points);
  std::vector<double> ratios;
  for (uint32_t k = 16; k <= 256; ++k) ratios.push_back(e[k - 1] / conjectured_optimum(k));
  for (uint32_t k = 16; k <= 256; k *= 2) EXPECT_LT(ratios[k - 16], 1.12) << "k = " << k;
  EXPECT_LT(*std::max_element(ratios.begin(), ratios.end()), 1.35);
  std::nth_element(ratios.begin(), ratios.begin() + ratios.size() / 2, ratios.end());
  EXPECT_LT(ratios[ratios.size() / 2], 1.2);
  // Random points' prefixes sit near sqrt(4 / (3 k)) / (0.8936 k^-3/4) = 1.29 k^(1/4): 5.2 at 256.
}

}  // namespace
}  // namespace sbn
