#pragma once
// Builds a progressive table: levels of doubling size (16, 32, ..., N). Each level keeps the
// points of the one before and appends the new ones, either greedily (each the point of a
// seeded random pool farthest in summed chord from all points so far, then refined: the
// greedy eq. 4 sequence) or into the largest gaps (best of a few seeded random candidates).
// It then descends the objective over the weighted prefixes and aligned blocks of all points
// so far (progressive_descent.h). The order of the points is the order of insertion, unless
// a reorder pass sorts a level's new points by elimination.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "simulation/progressive_descent.h"
#include "simulation/subset_emphasis.h"

namespace sbn {

enum class Insertion { LargestGap, GreedySum };

struct ProgressiveOptions {
  Insertion insertion = Insertion::LargestGap;
  uint32_t pool = 65536;         // GreedySum: random candidates, shared by all the points of a level
  uint32_t first_level = 16;     // size of the first level
  double growth = 2.0;           // each level this many times the last (rounded up)
  uint64_t seed = 1;             // of the first level's random start and of the insertion candidates
  uint32_t candidates = 8;       // random candidates per inserted point; the farthest from the set wins
  uint32_t reorder_passes = 0;   // per level: reorder the new points by elimination, descend again
  uint32_t movable_levels = 0;   // > 0: only the points of the last this-many levels move
  uint32_t final_passes = 0;     // at the end: reorder every level's points by elimination, descend again
  uint32_t emphasis_rounds = 0;  // per level: descend again this many times, each time with the
  double emphasis_power = 8;     // weights of a SubsetEmphasis round of this exponent
  uint32_t swap_trials = 0;      // per level, after the rounds: swap trials per new point of the
                                 // level (order_swaps.h) under the rounds' weights, then one more descent
  EmphasisTargets targets;
  PrefixWeights weights;
  ProgressiveSettings descent;                  // per level (on_iteration is ignored)
  std::function<void(const std::string&)> log;  // one line per level, if set
};

struct ProgressiveLevel {
  uint32_t size = 0, iterations = 0, evaluations = 0;
  std::string stop;
  double objective_before = 0, objective_after = 0, seconds = 0;
};

struct ProgressiveBuild {
  Points points;
  std::vector<ProgressiveLevel> levels;
  double seconds = 0;
};

// Throws std::invalid_argument for n < 2 or first_level < 2.
ProgressiveBuild build_progressive(uint32_t n, const ProgressiveOptions& options = {});

// Appends `count` points to `points`, each the farthest (largest nearest-neighbour distance)
// of `candidates` random points drawn from rng seed `seed`.
void insert_in_gaps(Points& points, uint32_t count, uint32_t candidates, uint64_t seed);

// Appends `count` points to `points`, each maximising its summed chord distance to all points
// before it (so it lowers eq. 4 of the prefix it ends the most): the best of a pool of `pool`
// seeded random points, then refined by projected gradient ascent. O((N + pool) count).
void insert_greedy(Points& points, uint32_t count, uint32_t pool, uint64_t seed);

// Orders a finished set so that its prefixes are even: repeatedly removes the point whose
// removal leaves the lowest eq. 4 energy (the one with the smallest sum of chords to the
// rest, the most crowded), and returns the points in reverse order of removal. O(N^2).
Points order_by_elimination(const Points& points);

// The same for the points from index `first` on, the ones before staying first and in order:
// the removal that leaves the lowest energy is taken among the later points only.
void order_tail_by_elimination(Points& points, size_t first);

}  // namespace sbn
