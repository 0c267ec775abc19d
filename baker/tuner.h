#pragma once
// Per-size tuning: structure-free (seeded random) starts, the paper's dynamics with the
// charge qs searched per size (stage 1), then a double-precision descent of eq. 4 itself
// (stage 2); the sets of baker/starts of that size, each descended as one more candidate; then
// basin hops from the lowest (stage 3). The lowest final energy wins. The search is
// documented in docs/baking.md.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "device/device.h"
#include "sets/point_set.h"
#include "simulation/energy_descent.h"
#include "simulation/fast_energy_descent.h"
#include "simulation/params.h"

namespace sbn {

struct TuneSettings {
  Law law = Law::InverseSquare;
  uint32_t max_iterations = 2000;  // stage 1, per candidate
  double tolerance = 1e-6;         // rad; a candidate stops once no point moves more
  // ... or once `check_every` more iterations lowered the energy by less than this (relative).
  uint32_t check_every = 200;
  double plateau = 1e-4;
  uint32_t steps_per_start = 2;  // qs candidates on the first start (1 above N = 1024)
  uint64_t seed = 1;             // random starts use seeds seed, seed+1, ...
  // Stage 2: the descent of eq. 4, run on the best stage-1 set of every start.
  DescentSettings descent;
  // Above this size there is no stage 1 (the device's all-pairs sum costs N^2 per iteration:
  // minutes per hundred iterations at N = 16384 on lavapipe) and stage 2 runs on the
  // near-linear pair sum from the table of N / 4 refined (refined_start.h, docs/scaling.md).
  uint32_t fast_above = 4096;
  // 12 nodes, not the sum's default 8: near a minimum the tangential gradient is small, and at
  // 8 nodes the sum's error was 58-70% of it at N = 16384-65536 (0.3% at 12; docs/scaling.md).
  FastChordSettings fast_sum{12, 0.9, 64};
  double fast_rebuild_spacings = 2.0;
  // The refined start is a crystal already: a few hundred iterations relax it, and beyond that
  // the descent mostly follows the approximate sum's own error (docs/scaling.md).
  uint32_t fast_iterations = 200;
  // Stage 3, up to fast_above: hops from the lowest minimum (basin_hops.h); hop h uses seed
  // seed + hop_seed_offset + h. hops: the number, or basin_hops(N) when unset.
  std::optional<uint32_t> hops;
  double hop_sigma = 0.3;  // mean spacings
  uint64_t hop_seed_offset = 1000;
  // The hops and the published start descend to convergence: a hop's minimum is compared with
  // the best to a few parts in 1e9, below the 3000-iteration stage 2's stopping point.
  DescentSettings converged_descent{20000, 1e-13, 30, {}};
};

uint32_t hops_at(const TuneSettings& settings, uint32_t n);

// Seeded random starts tried at size n: many where sets are cheap and minima many.
uint32_t random_starts(uint32_t n);

struct Candidate {
  std::string start;  // "random:SEED", "womersley:meNNNNN", "hop:H", or "refined:M" above fast_above
  double qs = 0;
  uint32_t iterations = 0;        // stage 1
  std::string stop;               // stage 1: converged, plateau or iteration-limit
  double dynamics_energy = 0;     // after stage 1
  double seconds = 0;             // stage 1
  bool descended = false;         // stage 2 ran on this candidate
  bool fast = false;              // stage 2 ran on the near-linear sum (no stage 1); energy is its own
  bool published = false;         // started from a set of baker/starts (TuneInputs::starts)
  bool globally_ordered = false;  // a hop's lower minimum refused for its spectral roughness
  uint32_t builds = 0;            // with fast: structures built
  DescentResult descent;          // stage 2 (points cleared)
  double energy = 0;              // final: after stage 2 if it ran, else after stage 1
};

struct HopSummary {
  uint32_t steps = 0, accepted = 0;
  double energy_before = 0;  // the lowest minimum before the hops
  double seconds = 0;
};

struct TuneResult {
  Points points;
  // The start the best set descends from (for the structure measure): a hop's start is the
  // minimum it perturbs, so after hops this stays the start of the minimum the hops began at.
  Points start;
  Candidate best;
  Candidate origin;  // the best before the hops (the best itself without hops)
  HopSummary hops;
  std::vector<Candidate> tried;
  double seconds = 0;
};

struct TuneInputs {
  // Above settings.fast_above (required): the table of refinement_parent(n) points. The one
  // candidate starts from it refined, its points and start come back in one seeded shuffled
  // order, and best.energy is the approximate sum's: the caller checks it exactly.
  const Points* parent = nullptr;
  // Optional: sets of n points from baker/starts (public_starts.h), each descended as one more
  // candidate (above fast_above on the near-linear sum), its order a seeded shuffle.
  struct Start {
    std::string name;
    const Points* points = nullptr;
  };
  std::vector<Start> starts;
};

// progress is called after each candidate's stage 1, after each stage 2 and after each hop.
TuneResult tune_size(const Device& device, uint32_t n, const TuneSettings& settings,
                     const std::function<void(const Candidate&)>& progress, const TuneInputs& inputs = {});

}  // namespace sbn
