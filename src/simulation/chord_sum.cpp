#include "simulation/chord_sum.h"

#include <algorithm>

#include "simulation/blocked_pair_sum.h"

namespace sbn {
namespace {

// Rows in at most 32 fixed blocks (at least 128 rows each).
long row_block(const Soa& p) { return std::max(128L, (long(p.x.size()) + 31) / 32); }

struct Unweighted {
  static constexpr bool kWeighted = false;
  struct Task {
    double operator()(long, long) const { return 1.0; }
  };
  Task task(long, long) const { return {}; }
};

// Within a task j > i, so w[j] is the pair's later-point weight.
struct LaterWeighted {
  static constexpr bool kWeighted = true;
  const double* w;
  struct Task {
    const double* w;
    double operator()(long, long j) const { return w[j]; }
  };
  Task task(long, long) const { return {w}; }
};

}  // namespace

double chord_sum_and_gradient(const Soa& p, Soa& grad) { return blocked_pair_sum(p, row_block(p), Unweighted{}, grad); }

double weighted_chord_sum_and_gradient(const Soa& p, const std::vector<double>& later_weight, Soa& grad) {
  return blocked_pair_sum(p, row_block(p), LaterWeighted{later_weight.data()}, grad);
}

}  // namespace sbn
