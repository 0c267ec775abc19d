// The aligned-block side of a progressive table: block energies and summaries, the pair sum
// whose weight depends on the prefix and the blocks a pair shares, the descent that weighs
// blocks, and the greedy insertion.
#include <gtest/gtest.h>

#include "support/soa.h"

#include <algorithm>
#include <bit>
#include <cmath>

#include "metrics/energy.h"
#include "metrics/prefix_energy.h"
#include "sets/basic_sets.h"
#include "simulation/block_chord_sum.h"
#include "simulation/progressive_build.h"
#include "simulation/progressive_descent.h"
#include "simulation/subset_emphasis.h"
#include "util/conjectured_optimum.h"

namespace sbn {
namespace {

using test::to_soa;

TEST(BlockEnergy, EveryCompleteBlockAgreesWithEnergyOfThatSlice) {
  Points p = random_points(100, 4);
  std::vector<double> e = block_energies(p, 32);
  ASSERT_EQ(e.size(), 3u);  // the partial block [96, 100) does not count
  for (size_t t = 0; t < 3; ++t) {
    Points b(p.begin() + long(32 * t), p.begin() + long(32 * (t + 1)));
    EXPECT_NEAR(e[t], energy(b), 1e-12 * energy(b));
  }
  EXPECT_THROW(block_energies(p, 0), std::invalid_argument);
}

TEST(BlockEnergy, SummariesCoverEveryPowerOfTwoBlockAndPrefixBand) {
  Points p = random_points(300, 5);
  std::vector<RatioSummary> b = block_summaries(p);
  ASSERT_EQ(b.size(), 4u);  // 16, 32, 64, 128 (2 x 128 <= 300 < 2 x 256)
  EXPECT_EQ(b[0].count, 18u);
  EXPECT_EQ(b[3].count, 2u);
  std::vector<double> e16 = block_energies(p, 16);
  double worst = 0;
  for (double x : e16) worst = std::max(worst, x / conjectured_optimum(16));
  EXPECT_EQ(b[0].worst, worst);
  std::vector<RatioSummary> bands = prefix_bands(prefix_energies(p));
  ASSERT_EQ(bands.size(), 3u);
  EXPECT_EQ(bands[0].from, 16u);
  EXPECT_EQ(bands[0].to, 63u);
  EXPECT_EQ(bands[2].from, 256u);
  EXPECT_EQ(bands[2].to, 300u);  // the last band ends at N
  EXPECT_EQ(bands[1].count, 192u);
}

// A pair weight laid out by hand, for a size that leaves a partial row group. Like the real
// one, shared[i][L] depends on i only through i >> L (the block of size 2^L that holds i).
PairWeights some_pair_weights(size_t n) {
  PairWeights w;
  w.levels = int(std::bit_width(n - 1));
  for (size_t j = 0; j < n; ++j) w.later.push_back(1.0 + 0.01 * double(j % 7));
  w.shared.assign(n * size_t(w.levels + 1), 0.0);
  for (size_t i = 0; i < n; ++i)
    for (int l = 0; l <= w.levels; ++l)
      w.shared[i * size_t(w.levels + 1) + size_t(l)] = 0.1 * l + 0.001 * double((i >> l) % 5);
  return w;
}

TEST(PairWeightedChordSum, MatchesThePairSumWrittenOut) {
  const size_t n = 300;
  Points pts = random_points(n, 8);
  PairWeights w = some_pair_weights(n);
  Soa p = to_soa(pts), g(n);
  double got = pair_weighted_chord_sum_and_gradient(p, w, g);
  double want = 0;
  std::vector<glm::dvec3> grad(n, glm::dvec3(0.0));
  for (uint32_t i = 0; i < n; ++i)
    for (uint32_t j = i + 1; j < n; ++j) {
      glm::dvec3 d = pts[i] - pts[j];
      double r = glm::length(d), wij = w.at(i, j);
      want += 2 * wij * r;
      grad[i] += 2 * wij * d / r, grad[j] -= 2 * wij * d / r;
    }
  EXPECT_NEAR(got, want, 1e-12 * want);
  for (size_t i : {0u, 1u, 127u, 128u, 255u, 299u}) {
    EXPECT_NEAR(g.x[i], grad[i].x, 1e-10);
    EXPECT_NEAR(g.z[i], grad[i].z, 1e-10);
  }
}

TEST(ProgressiveDescent, BlockObjectiveEqualsItsDefinitionAndFalls) {
  const size_t n = 256;
  Points start = random_points(n, 11);
  PrefixWeights pw;
  pw.block = 1.0;
  SubsetWeights w = subset_weights(n, pw);
  ASSERT_EQ(w.block.size(), 9u);
  EXPECT_TRUE(w.block[3].empty());  // K = 8 < min_prefix
  ASSERT_EQ(w.block[4].size(), 16u);
  EXPECT_EQ(w.block[4][5], 8.0);  // K = 16: 1 x 16 / 2
  ASSERT_EQ(w.block[7].size(), 2u);
  EXPECT_EQ(w.block[7][1], 64.0);   // K = 128 = N / 2
  EXPECT_TRUE(w.block[8].empty());  // K = N is the full set, not a block
  double f = 0, total = 0;          // the objective written out from its definition
  std::vector<double> e = prefix_energies(start);
  for (size_t k = 16; k <= n; ++k) f += std::pow(e[k - 1] / conjectured_optimum(k), 2), total += 1;
  for (uint32_t m = 4; m <= 7; ++m)
    for (double b : block_energies(start, 1u << m))
      f += w.block[m][0] * std::pow(b / conjectured_optimum(1u << m), 2), total += w.block[m][0];
  EXPECT_NEAR(progressive_objective(start, w), f / total, 1e-12);
  ProgressiveSettings s;
  s.max_iterations = 60;
  ProgressiveResult r = descend_progressive(start, w, s);
  EXPECT_LT(r.objective_after, 0.5 * r.objective_before);
  EXPECT_NEAR(r.objective_after, progressive_objective(r.points, w), 1e-12);
  // The block terms pull the blocks in: every block of 16 is better than the start's worst.
  double start_worst = 0, end_worst = 0;
  for (double b : block_energies(start, 16)) start_worst = std::max(start_worst, b);
  for (double b : block_energies(r.points, 16)) end_worst = std::max(end_worst, b);
  EXPECT_LT(end_worst, 0.7 * start_worst);
}

TEST(SubsetEmphasis, SubsetsAboveTheirTargetGainWeightAndThoseBelowLoseIt) {
  Points p = random_points(128, 12);
  PrefixWeights pw;
  pw.block = 1.0;
  pw.power_of_two = 8;
  pw.full_set = 2;
  EmphasisTargets targets;
  SubsetEmphasis e(128, pw, targets, 4.0);
  SubsetWeights base = subset_weights(128, pw);
  SubsetWeights same = e.weights();  // before any round: the plain weights
  EXPECT_EQ(same.prefix, base.prefix);
  EXPECT_EQ(same.block, base.block);
  e.update(p);
  SubsetWeights w = e.weights();
  // Random points are far above every target: every weight grows, by (ratio / target)^4.
  std::vector<double> pe = prefix_energies(p), b16 = block_energies(p, 16);
  const double r20 = pe[19] / conjectured_optimum(20);
  EXPECT_NEAR(w.prefix[19], base.prefix[19] * std::min(std::pow(r20 / targets.prefix, 4.0), SubsetEmphasis::kMaxFactor),
              1e-9 * w.prefix[19]);
  const double rb = b16[3] / conjectured_optimum(16);
  EXPECT_NEAR(w.block[4][3], base.block[4][3] * std::min(std::pow(rb / targets.block, 4.0), SubsetEmphasis::kMaxFactor),
              1e-9 * w.block[4][3]);
  // The power of two k = 64: its every-prefix share and its extra (8 x 32) scale apart.
  const double r64 = pe[63] / conjectured_optimum(64);
  const double f_prefix = std::min(std::pow(r64 / targets.prefix, 4.0), SubsetEmphasis::kMaxFactor);
  const double f_power =
      std::min(std::pow(r64 / (targets.power * EmphasisTargets::kStandaloneRatio), 4.0 * targets.limit_power_scale),
               SubsetEmphasis::kMaxFactor);
  EXPECT_NEAR(w.prefix[63], 1.0 * f_prefix + 8.0 * 32 * f_power, 1e-9 * w.prefix[63]);
  EXPECT_EQ(w.prefix[10], 0.0);  // below min_prefix: unweighted, whatever its ratio
  // A set below its targets loses weight: the first 16 of a descended set vs a loose target.
  EmphasisTargets loose;
  loose.prefix = 100, loose.block = 100, loose.power = 100, loose.full = 100;
  SubsetEmphasis down(128, pw, loose, 4.0);
  down.update(p);
  SubsetWeights d = down.weights();
  EXPECT_LT(d.prefix[19], base.prefix[19]);
  EXPECT_LT(d.block[4][3], base.block[4][3]);
  EXPECT_GE(d.prefix[19], base.prefix[19] * SubsetEmphasis::kMinFactor);
}

TEST(ProgressiveBuild, PressingTheFullSetLowersItsEnergy) {
  ProgressiveOptions o;
  o.insertion = Insertion::GreedySum;
  o.pool = 4096;
  o.weights.power_of_two = 1, o.weights.full_set = 0.25, o.weights.block = 0.25;
  o.emphasis_rounds = 1;
  o.descent.max_iterations = 100;
  o.targets.full_limit = 1.0;  // out of reach: every try is taken
  o.targets.full_limit_tries = 0;
  ProgressiveBuild plain = build_progressive(128, o);
  o.targets.full_limit_tries = 2;
  ProgressiveBuild pressed = build_progressive(128, o);
  EXPECT_LT(energy(pressed.points), energy(plain.points));
  ProgressiveBuild again = build_progressive(128, o);
  EXPECT_EQ(again.points, pressed.points);  // seeded and thread-count independent
}

TEST(GreedyInsertion, EachPointRaisesTheSummedChordAtLeastAsMuchAsThePoolsBest) {
  Points p = random_points(20, 3);
  Points before = p;
  insert_greedy(p, 1, 4096, 9);
  ASSERT_EQ(p.size(), 21u);
  auto summed = [&](const glm::dvec3& q) {
    double s = 0;
    for (const auto& x : before) s += glm::length(q - x);
    return s;
  };
  double best_pool = 0;
  for (const auto& q : random_points(4096, 9)) best_pool = std::max(best_pool, summed(q));
  EXPECT_GE(summed(p.back()), best_pool);
  EXPECT_NEAR(glm::length(p.back()), 1.0, 1e-12);
  Points again = before;
  insert_greedy(again, 1, 4096, 9);
  EXPECT_EQ(again.back(), p.back());  // seeded: the same point
  EXPECT_THROW(insert_greedy(again, 1, 0, 9), std::invalid_argument);
}

TEST(GreedyInsertion, GreedyPrefixesAreNearTheOptimum) {
  Points p;
  insert_greedy(p, 256, 16384, 1);
  PrefixRatios r = prefix_ratios(prefix_energies(p), 16);
  EXPECT_LT(r.median, 1.25);  // random points: about 10
  EXPECT_LT(r.worst, 1.40);
}

}  // namespace
}  // namespace sbn
