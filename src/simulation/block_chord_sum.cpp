#include "simulation/block_chord_sum.h"

#include <bit>

#include "simulation/blocked_pair_sum.h"

namespace sbn {

double PairWeights::at(uint32_t i, uint32_t j) const {
  const int level = std::bit_width(i ^ j);
  return later[j] + shared[size_t(i) * size_t(levels + 1) + size_t(level)];
}

namespace {

// Tasks are aligned groups of 2^kBlockRowsLog2 rows. Off their diagonal every pair of a task
// shares the same blocks (those of 2^8 and up that hold the first row), so one lookup serves it.
struct SharedBlockWeights {
  static constexpr bool kWeighted = true;
  const PairWeights& w;
  struct Task {
    const double* later;
    const double* shared;  // rows of levels + 1
    size_t stride;
    bool diagonal;
    double task_shared;
    double operator()(long i, long j) const {
      return later[j] + (diagonal ? shared[size_t(i) * stride + size_t(std::bit_width(uint64_t(i ^ j)))] : task_shared);
    }
  };
  Task task(long bi, long bj) const {
    const size_t stride = size_t(w.levels + 1);
    const double ts = bi == bj ? 0.0
                               : w.shared[size_t(bi << PairWeights::kBlockRowsLog2) * stride +
                                          size_t(std::bit_width(uint64_t(bi ^ bj)) + PairWeights::kBlockRowsLog2)];
    return {w.later.data(), w.shared.data(), stride, bi == bj, ts};
  }
};

}  // namespace

double pair_weighted_chord_sum_and_gradient(const Soa& p, const PairWeights& w, Soa& grad) {
  return blocked_pair_sum(p, 1L << PairWeights::kBlockRowsLog2, SharedBlockWeights{w}, grad);
}

}  // namespace sbn
