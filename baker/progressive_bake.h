#pragma once
// sbn-bake --progressive: one table per size whose every prefix is a good set
// (simulation/progressive_build.h), and the prefix measurements the manifest stores.
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>

#include "sets/point_set.h"
#include "simulation/progressive_build.h"

namespace sbn {

// The bake's choice on the trade-off between the full set and its prefixes (docs/progressive.md).
ProgressiveOptions default_progressive_options();

struct ProgressiveBake {
  Points points;                   // float32-rounded unit vectors, in table order
  double energy = 0;               // eq. 4 of all N points, as stored
  nlohmann::json tuning;           // levels, prefix ratios, structure of the prefixes, the greedy baseline
  double median_ratio = 0;         // median over k >= 16 of E_k / (0.8936 k^-3/4), as stored
  double greedy_median_ratio = 0;  // the same for the greedy sequence of this size
  double seconds = 0;
};

// standalone: energies of plain tables by size (for the ratio of each power-of-two prefix
// to the best single set of its size); sizes without one are reported without that ratio.
ProgressiveBake bake_progressive(uint32_t n, const ProgressiveOptions& options,
                                 const std::map<uint32_t, double>& standalone);

// The power-of-two targets relative to the optimum that the standalone tables give, by size
// 16..n (the tuning's "standalone_ratios_targeted"): a progressive table is current only while
// the plain tables beside it give the ones it recorded.
nlohmann::json standalone_ratios_targeted(uint32_t n, const ProgressiveOptions& options,
                                          const std::map<uint32_t, double>& standalone);

// Whether the bake writes it: its median prefix ratio below the greedy sequence's of its size.
// A progressive table that does not beat that one-line rule has no use.
inline bool beats_greedy_sequence(const ProgressiveBake& pb) { return pb.median_ratio < pb.greedy_median_ratio; }

// The prefix report for an ordered set: worst and median ratio of E_k to 0.8936 k^-3/4 over
// k = 16..N, and at checkpoints (every power of two, 1.5 x each, and N) the energy, the ratio to
// the optimum and to the standalone table of that size (where one is given), and the structure
// verdict.
nlohmann::json prefix_report(const Points& points, const std::map<uint32_t, double>& standalone);

// The baseline a progressive table has to beat: the greedy eq. 4 sequence of n points (each
// maximises its summed chord to the earlier ones, from `pool` seeded random points, refined;
// insert_greedy): its median and worst prefix ratio and its bands.
nlohmann::json greedy_baseline(uint32_t n, uint32_t pool, uint64_t seed);

}  // namespace sbn
