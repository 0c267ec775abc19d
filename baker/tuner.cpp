#include "tuner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "basin_hops.h"
#include "metrics/energy.h"
#include "metrics/structure.h"
#include "refined_start.h"
#include "sets/basic_sets.h"
#include "simulation/gpu_simulation.h"
#include "simulation/run_to_plateau.h"

namespace sbn {

uint32_t hops_at(const TuneSettings& settings, uint32_t n) {
  return n > settings.fast_above ? 0 : settings.hops.value_or(basin_hops(n));
}

uint32_t random_starts(uint32_t n) {
  if (n <= 256) return 8;
  if (n <= 1024) return 3;
  return 1;
}

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// A finished candidate: reported, and kept with its descended points (and start, unless it is
// a hop) if it is the lowest so far. The candidate keeps its record, not its points.
template <class Progress>
bool keep_if_lowest(TuneResult& result, Candidate& c, const Points* start, const Progress& progress) {
  Points final_points = std::move(c.descent.points);
  c.descent.points.clear();
  progress(c);
  if (!(c.energy < result.best.energy)) return false;
  result.best = c;
  result.points = std::move(final_points);
  if (start) result.start = *start;
  return true;
}

// A candidate with no stage 1: the exact descent from `start`.
Candidate descended_candidate(const std::string& name, const Points& start, const DescentSettings& d) {
  Candidate c;
  c.start = name;
  c.stop = "skipped";
  c.descent = descend_energy(start, d);
  c.descended = true;
  c.dynamics_energy = c.descent.energy_before;
  c.energy = c.descent.energy_after;
  return c;
}

// Global order by the spectral roughness, where it is judged (docs/structure.md).
bool globally_ordered(const Points& points) {
  return points.size() >= kMinRoughnessN && spectral_roughness(points) > kMaxSpectralRoughness;
}

// A descended candidate (its descent.points kept) and its start: where a chain of hops may begin.
struct Minimum {
  Candidate candidate;
  Points start;
};

// A set of baker/starts, in a seeded shuffled order (its own order follows its construction).
void try_published(TuneResult& result, const TuneSettings& s, const TuneInputs::Start& in, std::vector<Minimum>& minima,
                   const std::function<void(const Candidate&)>& progress) {
  Points start = *in.points;
  seeded_shuffle(start, s.seed);
  Candidate c = descended_candidate(in.name, start, s.converged_descent);
  c.published = true;
  minima.push_back({c, start});
  keep_if_lowest(result, c, &start, progress);
  result.tried.push_back(c);
}

// Stage 3: chains of hops, each from one of the lowest minima found (the lowest first); a hop
// perturbs its chain's lowest minimum so far and descends it to convergence. Chain c, hop h
// uses seed seed + hop_seed_offset + 1000 c + h.
void basin_hop(TuneResult& result, uint32_t n, const TuneSettings& s, std::vector<Minimum> minima,
               const std::function<void(const Candidate&)>& progress) {
  auto t0 = Clock::now();
  result.origin = result.best;
  result.hops.energy_before = result.best.energy;
  std::stable_sort(minima.begin(), minima.end(),
                   [](const Minimum& a, const Minimum& b) { return a.candidate.energy < b.candidate.energy; });
  const size_t chains = std::min<size_t>(hop_chains(n), minima.size());
  for (size_t chain = 0; chain < chains && hops_at(s, n) > 0; ++chain) {
    Minimum here = minima[chain];
    for (uint32_t h = 0; h < hops_at(s, n); ++h) {
      Points start =
          jittered(here.candidate.descent.points, s.hop_sigma, s.seed + s.hop_seed_offset + 1000 * chain + h);
      Candidate c = descended_candidate("hop:" + std::to_string(h + 1), start, s.converged_descent);
      if (chains > 1) c.start = "hop:" + std::to_string(chain + 1) + "." + std::to_string(h + 1);
      c.qs = here.candidate.qs;
      ++result.hops.steps;
      // A lower minimum with global order is not taken, by the chain nor as the table: hops
      // reach ordered minima (at N = 512 one 8.6e-7 below its chain's best had a spectral
      // roughness of 0.574), and every table must be structure-free (docs/structure.md).
      const bool lower = c.energy < here.candidate.energy;
      c.globally_ordered = lower && globally_ordered(c.descent.points);
      if (lower && !c.globally_ordered) {
        here.candidate.energy = c.energy;
        here.candidate.descent.points = c.descent.points;
      }
      if (c.globally_ordered) {
        c.descent.points.clear();
        progress(c);
      } else if (keep_if_lowest(result, c, &minima[chain].start, progress)) {
        // A hop's start is the minimum it perturbs: the chain's origin stays the recorded start.
        ++result.hops.accepted;
        result.origin = minima[chain].candidate;
      }
      result.tried.push_back(c);
    }
  }
  result.hops.seconds = since(t0);
}

// Stage 1: the paper's dynamics from one start, until converged, plateau or the limit.
Candidate run_dynamics(const Device& device, const TuneSettings& s, const std::string& start_name, const Points& start,
                       double qs, Points& out) {
  auto t0 = Clock::now();
  SimParams p;
  p.law = s.law;
  p.qs = qs;
  p.tolerance = s.tolerance;
  GpuSimulation sim(device, p, start);
  PlateauRun run = run_to_plateau(sim, {s.max_iterations, s.check_every, s.plateau});
  out = sim.positions();
  Candidate c;
  c.start = start_name;
  c.qs = qs;
  c.iterations = run.run.iterations;
  c.stop = run.stop;
  c.dynamics_energy = c.energy = run.energy;
  c.seconds = since(t0);
  return c;
}
// Above fast_above: the descent on the near-linear sum from `start`, the result and `start`
// in one seeded shuffled order (one permutation for both, so the neighbour memory against the
// start still compares the same points).
void tune_fast(TuneResult& result, const TuneSettings& s, const std::string& name, Points start,
               const std::function<void(const Candidate&)>& progress, bool published = false) {
  Candidate c;
  c.start = name;
  c.published = published;
  c.stop = "skipped";
  FastDescentSettings fs;
  fs.descent = s.descent;
  fs.descent.max_iterations = std::min(s.descent.max_iterations, s.fast_iterations);
  fs.sum = s.fast_sum;
  fs.rebuild_spacings = s.fast_rebuild_spacings;
  fs.exact_check = false;
  FastDescentResult d = descend_energy_fast(start, fs);
  c.descended = c.fast = true;
  c.builds = d.builds;
  c.dynamics_energy = d.energy_before;
  c.energy = d.approx_energy_after;
  c.descent = d;
  seeded_shuffle(start, s.seed);
  seeded_shuffle(c.descent.points, s.seed);
  keep_if_lowest(result, c, &start, progress);
  result.tried.push_back(c);
  result.origin = result.best;
}

}  // namespace

TuneResult tune_size(const Device& device, uint32_t n, const TuneSettings& s,
                     const std::function<void(const Candidate&)>& progress, const TuneInputs& in) {
  auto t0 = Clock::now();
  TuneResult result;
  result.best.energy = INFINITY;
  double best_qs = default_qs(n, s.law);
  if (n > s.fast_above) {
    if (!in.parent) throw std::invalid_argument("tune_size: N=" + std::to_string(n) + " needs the table it refines");
    tune_fast(result, s, "refined:" + std::to_string(in.parent->size()), refine_by_four(*in.parent, n), progress);
    for (const TuneInputs::Start& start : in.starts) tune_fast(result, s, start.name, *start.points, progress, true);
    result.seconds = since(t0);
    return result;
  }
  std::vector<Minimum> minima;
  for (uint32_t k = 0; k < random_starts(n); ++k) {
    std::string name = "random:" + std::to_string(s.seed + k);
    Points start = random_points(n, s.seed + k);
    // Stage 1. On the first start, walk log qs from the default in steps of sqrt(2) (the
    // default, one step down, then on in the better direction while it improves); the
    // other starts use the best qs found.
    std::vector<Candidate> cands;
    std::vector<Points> sets;
    auto dynamics = [&](double qs) {
      Points pts;
      cands.push_back(run_dynamics(device, s, name, start, qs, pts));
      sets.push_back(std::move(pts));
      progress(cands.back());
      return cands.back().energy;
    };
    if (k == 0) {
      auto qs_at = [&](int step) { return default_qs(n, s.law) * std::pow(std::sqrt(2.0), step); };
      // Above N = 1024 one candidate: the eq. 4 descent after it evens out what a second qs
      // would win (measured in docs/baking.md), and each candidate costs a minute there.
      uint32_t budget = n > 1024 ? 1 : s.steps_per_start;
      int at = 0;
      double e = dynamics(qs_at(0));
      if (--budget > 0) {
        double down = dynamics(qs_at(-1));
        --budget;
        int dir = down < e ? -1 : +1;
        if (dir < 0) at = -1, e = down;
        while (budget-- > 0) {
          double next = dynamics(qs_at(at + dir));
          if (!(next < e)) break;
          at += dir, e = next;
        }
      }
      best_qs = qs_at(at);
    } else {
      dynamics(best_qs);
    }
    size_t b = size_t(std::min_element(cands.begin(), cands.end(),
                                       [](const Candidate& x, const Candidate& y) { return x.energy < y.energy; }) -
                      cands.begin());
    // Stage 2 on this start's best set.
    Candidate& c = cands[b];
    c.descent = descend_energy(sets[b], s.descent);
    c.descended = true;
    c.energy = c.descent.energy_after;
    minima.push_back({c, start});
    keep_if_lowest(result, c, &start, progress);
    result.tried.insert(result.tried.end(), cands.begin(), cands.end());
  }
  for (const TuneInputs::Start& start : in.starts) try_published(result, s, start, minima, progress);
  basin_hop(result, n, s, std::move(minima), progress);
  result.seconds = since(t0);
  return result;
}

}  // namespace sbn
