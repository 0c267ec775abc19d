#pragma once
// Eq. 4 of every prefix of an ordered set at once: the quality of a progressive table,
// whose first k points are meant to be a good k-point set for every k.
#include <cstdint>
#include <vector>

#include "sets/point_set.h"

namespace sbn {

// energies[k - 1] = E_k of points[0 .. k-1], for k = 1 .. N, in double, in O(N^2) (one pass
// over the pairs). Points are renormalised in double first, as energy() does; each E_k
// agrees with energy() on the prefix to rounding (tests/metrics).
std::vector<double> prefix_energies(const Points& points);

// The prefixes k = from..N against the conjectured optimum: ratio[k - from] = E_k / (0.8936
// k^-3/4), the worst ratio and its k (the first on a tie), and the median (the upper middle
// one). energies as prefix_energies gives them; from in 1..N.
struct PrefixRatios {
  std::vector<double> ratio;
  double worst = 0, median = 0;
  uint32_t worst_k = 0;
};
PrefixRatios prefix_ratios(const std::vector<double>& energies, uint32_t from);

// Eq. 4 of every complete aligned block [tK, (t+1)K) of an ordered set, t = 0 .. N/K - 1: what
// frame t of a renderer that takes K directions a frame from the table sees. O(N K), double,
// renormalised as prefix_energies. Throws std::invalid_argument for K < 1.
std::vector<double> block_energies(const Points& points, uint32_t block);

// Ratios to the optimum over the points' prefixes in the bands [16, 63], [64, 255], ... (each
// 4 x the one before, the last ending at N) and over the aligned blocks of each power-of-two
// size from 16 to N/2: the figures the bake reports for a progressive table.
struct RatioSummary {
  uint32_t from = 0, to = 0;  // band of prefix sizes, or the block size twice
  uint32_t count = 0;         // prefixes or blocks summarised
  double median = 0, worst = 0;
  uint32_t worst_at = 0;  // the worst prefix's k, or the worst block's t
};
std::vector<RatioSummary> prefix_bands(const std::vector<double>& prefix_energies);
std::vector<RatioSummary> block_summaries(const Points& points);

}  // namespace sbn
