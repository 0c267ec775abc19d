#pragma once
// Descent for a progressive table: one ordered set whose every prefix should be a good set
// of its own size. Minimises a weighted sum over prefixes k of (E_k / E*_k)^2, where E_k is
// eq. 4 of the first k points and E*_k = 0.8936 k^-3/4 the conjectured optimum. A pair
// (i < j) lies in every prefix k > j, so the objective is one pair sum whose pair weight
// depends only on the later index: the cost of one eq. 4 evaluation. docs/progressive.md.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sets/point_set.h"

namespace sbn {

struct PrefixWeights {
  uint32_t min_prefix = 16;   // prefixes below this carry no weight
  double every_prefix = 1.0;  // weight of each k in [min_prefix, N]
  double power_of_two = 0.0;  // extra weight at k = 2^m, times the k/2 prefixes since 2^(m-1)
  double full_set = 0.0;      // extra weight at k = N, as a share of all the prefixes' weight above
};

// Weight w_k per prefix size k (index k - 1), zero below min_prefix.
std::vector<double> prefix_weights(size_t n, const PrefixWeights& w);

struct ProgressiveSettings {
  uint32_t max_iterations = 3000;
  double objective_stall = 1e-9;  // stop once 10 iterations lowered the objective by less, relative
  uint32_t memory = 30;
  uint32_t frozen = 0;                                         // the first `frozen` points stay where they are
  std::function<void(uint32_t, double, double)> on_iteration;  // (iteration, objective, seconds)
};

struct ProgressiveResult {
  Points points;
  uint32_t iterations = 0, evaluations = 0;
  std::string stop;                                  // "converged", "iteration-limit" or "precision-limit"
  double objective_before = 0, objective_after = 0;  // sum_k w_k (E_k/E*_k)^2 / sum_k w_k
  double seconds = 0;
};

// weights: one per prefix size (prefix_weights). The order of the points is kept.
ProgressiveResult descend_progressive(const Points& start, const std::vector<double>& weights,
                                      const ProgressiveSettings& settings = {});

}  // namespace sbn
