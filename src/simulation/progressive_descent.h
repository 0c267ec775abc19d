#pragma once
// Descent for a progressive table: one ordered set whose every prefix, and every aligned
// block [tK, (t+1)K) of a power-of-two size K, should be a good set of its own size.
// Minimises a weighted sum of (E / E*)^2 over those subsets, where E is eq. 4 of the subset
// and E* = 0.8936 k^-3/4 the conjectured optimum of its size. A pair (i < j) lies in every
// prefix k > j and in the blocks of size 2^m >= 2^bit_width(i ^ j) that hold i, so the
// objective is one pair sum with a weight per pair (block_chord_sum.h): the cost of one
// eq. 4 evaluation. docs/progressive.md.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sets/point_set.h"
#include "simulation/block_chord_sum.h"

namespace sbn {

struct PrefixWeights {
  uint32_t min_prefix = 16;   // prefixes below this carry no weight
  double every_prefix = 1.0;  // weight of each k in [min_prefix, N]
  double power_of_two = 0.0;  // extra weight at k = 2^m, times the k/2 prefixes since 2^(m-1)
  double full_set = 0.0;      // extra weight at k = N, as a share of all the prefixes' weight above
  double block = 0.0;         // weight of each complete aligned block of size K = 2^m in
                              // [min_prefix, N/2], times K/2 (as a power of two's extra)
};

// Weight w_k per prefix size k (index k - 1), zero below min_prefix.
std::vector<double> prefix_weights(size_t n, const PrefixWeights& w);

// What the descent weighs: one weight per prefix size (index k - 1) and one per complete
// aligned block: block[m][t] for the block [t 2^m, (t + 1) 2^m). Missing entries weigh 0.
struct SubsetWeights {
  std::vector<double> prefix;
  std::vector<std::vector<double>> block;
};
SubsetWeights subset_weights(size_t n, const PrefixWeights& w);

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
  double objective_before = 0, objective_after = 0;  // sum w (E/E*)^2 / sum w over the weighted subsets
  double seconds = 0;
};

// The order of the points is kept. Throws std::invalid_argument for N < 2, a prefix weight
// list of the wrong length or all weights zero.
ProgressiveResult descend_progressive(const Points& start, const SubsetWeights& weights,
                                      const ProgressiveSettings& settings = {});
// Prefixes only (prefix_weights).
ProgressiveResult descend_progressive(const Points& start, const std::vector<double>& prefix_weights,
                                      const ProgressiveSettings& settings = {});

// The objective as a pair sum: sum w (E/E*)^2 / sum w = constant - sum over ordered pairs of
// weight(i, j) |x_i - x_j|, weight from the returned tables (block_chord_sum.h). Throws
// std::invalid_argument if all weights are zero.
PairWeights progressive_pair_weights(size_t n, const SubsetWeights& weights, double* constant = nullptr);

// sum w (E/E*)^2 / sum w over the weighted prefixes and blocks of `points`.
double progressive_objective(const Points& points, const SubsetWeights& weights);

}  // namespace sbn
