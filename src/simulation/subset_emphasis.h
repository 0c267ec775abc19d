#pragma once
// Multiplicative weights for a progressive descent: after each round the weight of every
// weighted subset (prefix, aligned block, power-of-two prefix, full set) is multiplied by
// (ratio / target)^power, ratio being its E / E* now. Subsets above their target gain weight
// and those below lose it, round after round, so the descent settles where the targets are
// met as evenly as the points allow instead of where one fixed weighting puts it.
#include <cstdint>
#include <map>
#include <vector>

#include "simulation/progressive_descent.h"

namespace sbn {

struct EmphasisTargets {
  double prefix = 1.15;  // every prefix, ratio to 0.8936 k^-3/4
  double block = 1.18;   // every aligned block
  double power = 1.045;  // power-of-two prefixes k < N, times the standalone table's ratio
  double full = 1.004;   // the full set, times the standalone table's ratio
  // The powers of two and the full set are limits to meet rather than figures to balance:
  // their exponent is this many times the others', so a miss gains weight fast.
  double limit_power_scale = 4;
  // The table's full set must end below this (times the standalone ratio): after the rounds,
  // the full set's weight is raised 4-fold and the set descended again until it does (at most
  // full_limit_tries times). The bake writes no table above spherical Fibonacci, which is
  // 1.0066 above the standalone table at N = 4096.
  double full_limit = 1.0055;
  uint32_t full_limit_tries = 4;
  // Ratio to the optimum of the standalone table of each size (sbn_NNNN); sizes not given
  // take kStandaloneRatio, what the baked tables reach (1.0058 to 1.0065 for N = 32..4096).
  std::map<uint32_t, double> standalone;
  static constexpr double kStandaloneRatio = 1.006;
  double standalone_ratio(uint32_t k) const;
};

class SubsetEmphasis {
 public:
  // Starts from subset_weights(n, base): every factor 1. power: the exponent of an update.
  SubsetEmphasis(uint32_t n, const PrefixWeights& base, const EmphasisTargets& targets, double power);
  // One round: every factor times (ratio in `points` / target)^power, kept within
  // [kMinFactor, kMaxFactor] so no subset's weight vanishes or swamps the rest.
  void update(const Points& points);
  SubsetWeights weights() const;
  // The full set's ratio to its standalone table, in `points`.
  double full_to_standalone(const Points& points) const;
  void press_full(double factor) { full_factor_ *= factor; }
  static constexpr double kMinFactor = 1e-3, kMaxFactor = 1e3;

 private:
  uint32_t n_;
  PrefixWeights base_;
  EmphasisTargets targets_;
  double power_;
  std::vector<double> prefix_factor_, power_factor_;  // per prefix size (index k - 1)
  double full_factor_ = 1;
  std::vector<std::vector<double>> block_factor_;  // [m][t], as SubsetWeights::block
};

}  // namespace sbn
