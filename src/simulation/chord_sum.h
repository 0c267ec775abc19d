#pragma once
// The pair sum behind eq. 4, sum over pairs of |x_i - x_j|, with its gradient, in double:
// shared by the descent of one set (energy_descent) and of a progressive table
// (progressive_descent), whose pairs carry a weight.
#include <cstddef>
#include <vector>

namespace sbn {

// Coordinates as separate arrays so the inner loop vectorises.
struct Soa {
  std::vector<double> x, y, z;
  explicit Soa(std::size_t n) : x(n), y(n), z(n) {}
};

// sum_ij |x_i - x_j| over ordered pairs, and its gradient d/dx_i = 2 sum_j (x_i - x_j) / |x_i - x_j|.
// Each unordered pair is visited once in fixed blocks whose partial sums are added in a
// fixed order, so the result does not depend on the thread count or schedule.
double chord_sum_and_gradient(const Soa& p, Soa& grad);

// The same with the pair (i, j), i < j, weighted by later_weight[j]: a pair counts in the
// prefixes that hold its later point. later_weight has one entry per point.
double weighted_chord_sum_and_gradient(const Soa& p, const std::vector<double>& later_weight, Soa& grad);

}  // namespace sbn
