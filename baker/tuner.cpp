#include "tuner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "metrics/energy.h"
#include "refined_start.h"
#include "sets/basic_sets.h"
#include "simulation/gpu_simulation.h"
#include "simulation/run_to_plateau.h"

namespace sbn {

uint32_t random_starts(uint32_t n) {
  if (n <= 256) return 8;
  if (n <= 1024) return 3;
  return 1;
}

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// A finished candidate: reported, and kept with its descended points and start if it is the
// lowest so far. The candidate keeps its record, not its points.
template <class Progress>
void keep_if_lowest(TuneResult& result, Candidate& c, const Points& start, const Progress& progress) {
  Points final_points = std::move(c.descent.points);
  c.descent.points.clear();
  progress(c);
  if (c.energy < result.best.energy) {
    result.best = c;
    result.points = std::move(final_points);
    result.start = start;
  }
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
// Above fast_above: one candidate, the parent refined and descended on the near-linear sum;
// its points and start come back in one seeded shuffled order.
void tune_refined(TuneResult& result, uint32_t n, const TuneSettings& s, const Points& parent,
                  const std::function<void(const Candidate&)>& progress) {
  Candidate c;
  c.start = "refined:" + std::to_string(parent.size());
  c.stop = "skipped";
  Points start = refine_by_four(parent, n);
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
  // One permutation for both, so the neighbour memory against the start still compares
  // the same points.
  seeded_shuffle(start, s.seed);
  seeded_shuffle(c.descent.points, s.seed);
  keep_if_lowest(result, c, start, progress);
  result.tried.push_back(c);
}

}  // namespace

TuneResult tune_size(const Device& device, uint32_t n, const TuneSettings& s,
                     const std::function<void(const Candidate&)>& progress, const Points* parent) {
  auto t0 = Clock::now();
  TuneResult result;
  result.best.energy = INFINITY;
  double best_qs = default_qs(n, s.law);
  if (n > s.fast_above) {
    if (!parent) throw std::invalid_argument("tune_size: N=" + std::to_string(n) + " needs the table it refines");
    tune_refined(result, n, s, *parent, progress);
    result.seconds = since(t0);
    return result;
  }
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
    keep_if_lowest(result, c, start, progress);
    result.tried.insert(result.tried.end(), cands.begin(), cands.end());
  }
  result.seconds = since(t0);
  return result;
}

}  // namespace sbn
