#pragma once
// The weighted pair sum of a progressive table whose prefixes and aligned blocks are both
// weighted. A pair (i < j) lies in every prefix k > j, and in the aligned block of size 2^m
// that holds both points for every m at or above bit_width(i ^ j). So its weight is
// later_weight[j] + shared[i][bit_width(i ^ j)]: still one pass over the pairs.
#include <cstdint>
#include <vector>

#include "simulation/chord_sum.h"

namespace sbn {

// Per pair weight tables. `later` has one entry per point. `shared` holds, for every point i
// and every level L = 0 .. levels, the weight of a pair (i, j > i) whose highest differing
// index bit is L - 1, so that the pair shares the aligned blocks of size 2^L and up. It
// depends on i because only complete blocks count, and only through i >> L (the block of
// size 2^L that holds i). levels = bit_width(N - 1). Pair-sum tasks are aligned groups of
// 2^kBlockRowsLog2 rows, so off their diagonal one lookup serves a whole task.
struct PairWeights {
  static constexpr int kBlockRowsLog2 = 7;  // pair-sum tasks are aligned 128-row blocks
  std::vector<double> later;
  std::vector<double> shared;  // [i * (levels + 1) + L]
  int levels = 0;
  double at(uint32_t i, uint32_t j) const;  // i < j
};

// sum over ordered pairs of weight(i, j) |x_i - x_j| and its gradient, in fixed blocks added
// in a fixed order: independent of the thread count or schedule.
double pair_weighted_chord_sum_and_gradient(const Soa& p, const PairWeights& w, Soa& grad);

}  // namespace sbn
