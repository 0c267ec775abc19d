#pragma once
// Per-size tuning of the charge qs: runs the simulation for a few candidates and keeps the
// lowest energy (eq. 4). The search is documented in docs/baking.md.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "device/device.h"
#include "sets/point_set.h"
#include "simulation/params.h"

namespace sbn {

struct TuneSettings {
  Law law = Law::InverseSquare;
  uint32_t max_iterations = 2000;    // per candidate
  double tolerance = 1e-6;           // rad; a candidate stops once no point moves more
  // ... or once `check_every` more iterations lowered the energy by less than this (relative).
  uint32_t check_every = 200;
  double plateau = 1e-5;
  uint32_t steps_per_start = 4;      // qs candidates per start
  // Seeded random starts only up to this N: above it they cost more iterations than they
  // win. Raise it (--random-start-max-n) for large tables free of Fibonacci's spiral order.
  uint32_t random_start_max_n = 1024;
  uint64_t seed = 1;
  uint32_t extra_seeds = 8;          // further random starts (seeds seed+1..), at the best qs so far
  uint32_t extra_seeds_max_n = 512;  // ... only up to this N
};

struct Candidate {
  std::string start;  // "fibonacci" or "random:SEED"
  double qs = 0;
  uint32_t iterations = 0;
  std::string stop;
  double energy = 0;
  double seconds = 0;
};

struct TuneResult {
  Points points;
  Candidate best;
  std::vector<Candidate> tried;
  double seconds = 0;
};

// progress(candidate_index, candidate) is called after each candidate.
TuneResult tune_size(const Device& device, uint32_t n, const TuneSettings& settings,
                     const std::function<void(const Candidate&)>& progress);

}  // namespace sbn
