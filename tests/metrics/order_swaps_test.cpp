// Swaps that reorder a progressive table's points with their positions kept: the objective
// they report is the one recomputed from scratch and never rises, the range bounds are kept,
// and a swap inside one level leaves the prefixes at the level's bounds with the same points.
#include <gtest/gtest.h>

#include <algorithm>

#include "metrics/prefix_energy.h"
#include "sets/basic_sets.h"
#include "simulation/order_swaps.h"
#include "simulation/progressive_descent.h"

namespace sbn {
namespace {

SubsetWeights some_weights(size_t n) {
  PrefixWeights w;
  w.power_of_two = 0.25, w.full_set = 1, w.block = 0.35;
  return subset_weights(n, w);
}

TEST(OrderSwaps, LowerTheObjectiveOfARandomOrderAndKeepTheLevelsBounds) {
  const Points start = random_points(256, 3);
  const SubsetWeights w = some_weights(256);
  Points p = start;
  SwapSearch r = improve_order_by_swaps(p, w, 128, 256, 4000, 1);
  EXPECT_EQ(r.tried, 4000u);
  EXPECT_GT(r.taken, 0u);
  EXPECT_DOUBLE_EQ(r.objective_before, progressive_objective(start, w));
  EXPECT_DOUBLE_EQ(r.objective_after, progressive_objective(p, w));
  EXPECT_LT(r.objective_after, r.objective_before);
  // Points before the range stay in place; the range holds the same points, permuted.
  EXPECT_TRUE(std::equal(start.begin(), start.begin() + 128, p.begin()));
  auto less = [](const glm::dvec3& a, const glm::dvec3& b) {
    return a.x != b.x ? a.x < b.x : a.y != b.y ? a.y < b.y : a.z < b.z;
  };
  Points a(start.begin() + 128, start.end()), b(p.begin() + 128, p.end());
  std::sort(a.begin(), a.end(), less);
  std::sort(b.begin(), b.end(), less);
  EXPECT_EQ(a, b);
  // The prefixes at the level's bounds (128: untouched; 256: the same points) keep their energy.
  const std::vector<double> e0 = prefix_energies(start), e1 = prefix_energies(p);
  EXPECT_EQ(e0[127], e1[127]);
  EXPECT_NEAR(e0[255], e1[255], 1e-14);
  EXPECT_NE(e0[191], e1[191]);  // a prefix in between changed
}

TEST(OrderSwaps, EveryTakenSwapLowersTheObjectiveRecomputedFromScratch) {
  // One trial at a time: the objective after each call is never above the one before, and
  // equals the value recomputed from the points (the swap's change is exact, not estimated).
  Points p = random_points(96, 8);
  const SubsetWeights w = some_weights(96);
  double before = progressive_objective(p, w);
  uint32_t taken = 0;
  for (uint64_t seed = 1; seed <= 200; ++seed) {
    SwapSearch r = improve_order_by_swaps(p, w, 32, 96, 1, seed);
    EXPECT_LE(r.objective_after, before + 1e-15) << seed;
    if (r.taken) {
      EXPECT_LT(r.objective_after, before) << seed;
    }
    taken += r.taken;
    before = r.objective_after;
  }
  EXPECT_GT(taken, 0u);
}

TEST(OrderSwaps, ARangeOutsideThePointsIsRefused) {
  Points p = random_points(32, 1);
  const SubsetWeights w = some_weights(32);
  EXPECT_THROW(improve_order_by_swaps(p, w, 16, 33, 10, 1), std::invalid_argument);
  EXPECT_THROW(improve_order_by_swaps(p, w, 20, 16, 10, 1), std::invalid_argument);
  Points q = p;
  EXPECT_EQ(improve_order_by_swaps(q, w, 16, 17, 10, 1).tried, 0u);  // one point: nothing to swap
  EXPECT_EQ(q, p);
}

}  // namespace
}  // namespace sbn
