#include "simulation/block_chord_sum.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <utility>

namespace sbn {

double PairWeights::at(uint32_t i, uint32_t j) const {
  const int level = std::bit_width(i ^ j);
  return later[j] + shared[size_t(i) * size_t(levels + 1) + size_t(level)];
}

double pair_weighted_chord_sum_and_gradient(const Soa& p, const PairWeights& w, Soa& grad) {
  const long n = long(p.x.size());
  constexpr long block = 1L << PairWeights::kBlockRowsLog2;
  const long nb = (n + block - 1) / block;
  const size_t stride = size_t(w.levels + 1);
  std::vector<std::pair<long, long>> tasks;
  for (long bi = 0; bi < nb; ++bi)
    for (long bj = bi; bj < nb; ++bj) tasks.push_back({bi, bj});
  const long nt = long(tasks.size());
  std::vector<double> sums(nt), parts(size_t(nt) * 6 * block, 0.0);
#pragma omp parallel for schedule(dynamic, 1) if (n >= 1024)
  for (long t = 0; t < nt; ++t) {
    const long bi = tasks[t].first, bj = tasks[t].second;
    const long i0 = bi * block, i1 = std::min(n, i0 + block);
    const long j0 = bj * block, j1 = std::min(n, j0 + block);
    double* gi = &parts[size_t(t) * 6 * block];
    double* gj = gi + 3 * block;
    std::vector<double> gjx(block, 0.0), gjy(block, 0.0), gjz(block, 0.0);
    // Off the diagonal every pair of the task shares the same blocks: one constant.
    // Blocks of 2^8 and up that hold row i0 hold every row of its group.
    const double task_shared =
        bi == bj ? 0.0 : w.shared[size_t(i0) * stride + std::bit_width(uint64_t(bi ^ bj)) + PairWeights::kBlockRowsLog2];
    double s = 0;
    for (long i = i0; i < i1; ++i) {
      const double xi = p.x[i], yi = p.y[i], zi = p.z[i];
      const double* shared_row = &w.shared[size_t(i) * stride];
      const long js = bi == bj ? i + 1 : j0;
      double si = 0, gx = 0, gy = 0, gz = 0;
#pragma omp simd reduction(+ : si, gx, gy, gz)
      for (long j = js; j < j1; ++j) {
        double dx = xi - p.x[j], dy = yi - p.y[j], dz = zi - p.z[j];
        double r = std::sqrt(dx * dx + dy * dy + dz * dz);
        double inv = r > 0 ? 1.0 / r : 0.0;
        const double wij =
            w.later[j] + (bi == bj ? shared_row[std::bit_width(uint64_t(i ^ j))] : task_shared);
        r *= wij;
        inv *= wij;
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
