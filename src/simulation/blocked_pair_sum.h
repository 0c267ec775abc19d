#pragma once
// The one blocked pair sum behind every eq. 4 descent (chord_sum.cpp, block_chord_sum.cpp):
// sum over ordered pairs of w(i, j) |x_i - x_j| and its gradient, in double. Rows are cut into
// fixed blocks of `block` rows; every block pair (I <= J) is one task with its own partial
// sums, added in a fixed order, so the result does not depend on the thread count or schedule.
// Within a task j > i always.
//
// Weights: `Weights::kWeighted` false gives the plain sum (no multiply at all); otherwise
// `weights.task(I, J)` returns a callable w(i, j) for the pairs of that task.
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "simulation/chord_sum.h"

namespace sbn {

template <class Weights>
double blocked_pair_sum(const Soa& p, long block, const Weights& weights, Soa& grad) {
  const long n = long(p.x.size());
  const long nb = (n + block - 1) / block;
  std::vector<std::pair<long, long>> tasks;
  for (long bi = 0; bi < nb; ++bi)
    for (long bj = bi; bj < nb; ++bj) tasks.push_back({bi, bj});
  const long nt = long(tasks.size());
  // Per task: the pair sum, and gradient partials for block I then block J (xyz interleaved).
  std::vector<double> sums(nt), parts(size_t(nt) * 6 * block, 0.0);
  // Threads only where a task is worth a fork: on a loaded machine a parallel region per
  // evaluation of a small set costs more than the pairs (300x measured at N = 150).
#pragma omp parallel for schedule(dynamic, 1) if (n >= 1024)
  for (long t = 0; t < nt; ++t) {
    const long i0 = tasks[t].first * block, i1 = std::min(n, i0 + block);
    const long j0 = tasks[t].second * block, j1 = std::min(n, j0 + block);
    double* gi = &parts[size_t(t) * 6 * block];
    double* gj = gi + 3 * block;
    std::vector<double> gjx(block, 0.0), gjy(block, 0.0), gjz(block, 0.0);
    const auto w = weights.task(tasks[t].first, tasks[t].second);
    double s = 0;
    for (long i = i0; i < i1; ++i) {
      const double xi = p.x[i], yi = p.y[i], zi = p.z[i];
      const long js = tasks[t].first == tasks[t].second ? i + 1 : j0;
      double si = 0, gx = 0, gy = 0, gz = 0;
#pragma omp simd reduction(+ : si, gx, gy, gz)
      for (long j = js; j < j1; ++j) {
        double dx = xi - p.x[j], dy = yi - p.y[j], dz = zi - p.z[j];
        double r = std::sqrt(dx * dx + dy * dy + dz * dz);
        double inv = r > 0 ? 1.0 / r : 0.0;
        if constexpr (Weights::kWeighted) {
          const double wij = w(i, j);
          r *= wij;
          inv *= wij;
        }
        si += r;
        gx += dx * inv, gy += dy * inv, gz += dz * inv;
        gjx[j - j0] -= dx * inv, gjy[j - j0] -= dy * inv, gjz[j - j0] -= dz * inv;
      }
      s += si;
      gi[3 * (i - i0)] = gx, gi[3 * (i - i0) + 1] = gy, gi[3 * (i - i0) + 2] = gz;
    }
    for (long j = 0; j < j1 - j0; ++j) gj[3 * j] = gjx[j], gj[3 * j + 1] = gjy[j], gj[3 * j + 2] = gjz[j];
    sums[t] = s;
  }
  std::fill(grad.x.begin(), grad.x.end(), 0.0);
  std::fill(grad.y.begin(), grad.y.end(), 0.0);
  std::fill(grad.z.begin(), grad.z.end(), 0.0);
  double sum = 0, comp = 0;
  for (long t = 0; t < nt; ++t) {
    for (int side = 0; side < 2; ++side) {
      const long r0 = (side == 0 ? tasks[t].first : tasks[t].second) * block, r1 = std::min(n, r0 + block);
      const double* g = &parts[size_t(t) * 6 * block + size_t(side) * 3 * block];
      for (long r = r0; r < r1; ++r)
        grad.x[r] += 2 * g[3 * (r - r0)], grad.y[r] += 2 * g[3 * (r - r0) + 1], grad.z[r] += 2 * g[3 * (r - r0) + 2];
    }
    double y = 2 * sums[t] - comp, u = sum + y;  // 2: both orders of each pair
    comp = (u - sum) - y;
    sum = u;
  }
  return sum;
}

}  // namespace sbn
