// The progressive bake's acceptance: a table is written only if its median prefix beats the
// greedy sequence of its size, whose figures the manifest records beside the table's.
#include <gtest/gtest.h>

#include "progressive_bake.h"

namespace sbn {
namespace {

TEST(ProgressiveBake, TheDefaultsBeatTheGreedySequence) {
  ProgressiveBake pb = bake_progressive(128, default_progressive_options(), {});
  const nlohmann::json& g = pb.tuning.at("greedy_sequence");
  EXPECT_EQ(g.at("median_ratio_to_optimum").get<double>(), pb.greedy_median_ratio);
  EXPECT_EQ(pb.tuning.at("prefixes").at("median_ratio_to_optimum").get<double>(), pb.median_ratio);
  EXPECT_GT(pb.greedy_median_ratio, 1.0);
  EXPECT_TRUE(beats_greedy_sequence(pb)) << pb.median_ratio << " against " << pb.greedy_median_ratio;
}

TEST(ProgressiveBake, AnOrderWithoutDescentIsRefused) {
  // Largest-gap insertion from one candidate a point (random points in insertion order), one
  // descent iteration and no rounds: what a build that went wrong looks like.
  ProgressiveOptions o = default_progressive_options();
  o.insertion = Insertion::LargestGap;
  o.candidates = 1;
  o.emphasis_rounds = 0;
  o.descent.max_iterations = 1;
  ProgressiveBake pb = bake_progressive(128, o, {});
  EXPECT_FALSE(beats_greedy_sequence(pb)) << pb.median_ratio << " against " << pb.greedy_median_ratio;
}

}  // namespace
}  // namespace sbn
