#include "tuner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>

#include "metrics/energy.h"
#include "sets/basic_sets.h"
#include "simulation/gpu_simulation.h"

namespace sbn {

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// One candidate: runs until converged, plateau or the iteration limit.
Candidate run_candidate(const Device& device, const TuneSettings& s, const std::string& start_name,
                        const Points& start, double qs, Points& out) {
  auto t0 = Clock::now();
  SimParams p;
  p.law = s.law;
  p.qs = qs;
  p.max_iterations = s.max_iterations;
  p.tolerance = s.tolerance;
  GpuSimulation sim(device, p, start);
  uint32_t iterations = 0;
  std::string stop = "iteration-limit";
  double e_prev = energy(start), e_now = e_prev;
  out = start;
  while (iterations < p.max_iterations) {
    RunResult r = sim.run(std::min(s.check_every, p.max_iterations - iterations));
    iterations += r.iterations;
    out = sim.positions();
    e_now = energy(out);
    if (r.reason == StopReason::Converged) { stop = "converged"; break; }
    if ((e_prev - e_now) < s.plateau * e_now) { stop = "plateau"; break; }
    e_prev = e_now;
  }
  return {start_name, qs, iterations, stop, e_now, since(t0)};
}
}  // namespace

TuneResult tune_size(const Device& device, uint32_t n, const TuneSettings& s,
                     const std::function<void(const Candidate&)>& progress) {
  auto t0 = Clock::now();
  TuneResult result;
  result.best.energy = INFINITY;
  auto evaluate = [&](const std::string& name, const Points& start, double qs) {
    Points pts;
    Candidate c = run_candidate(device, s, name, start, qs, pts);
    result.tried.push_back(c);
    if (c.energy < result.best.energy) {
      result.best = c;
      result.points = std::move(pts);
    }
    progress(c);
    return c.energy;
  };

  std::vector<std::pair<std::string, Points>> searched = {{"fibonacci", fibonacci_points(n)}};
  if (n <= s.random_start_max_n)
    searched.push_back({"random:" + std::to_string(s.seed), random_points(n, s.seed)});

  for (const auto& [name, start] : searched) {
    // Walk in log qs from the default in steps of sqrt(2): the default, one step down,
    // then onwards in the better direction while the energy improves.
    auto qs_at = [&](int k) { return default_qs(n, s.law) * std::pow(std::sqrt(2.0), k); };
    uint32_t budget = s.steps_per_start;
    int k = 0;
    double e = evaluate(name, start, qs_at(0));
    if (--budget == 0) continue;
    double down = evaluate(name, start, qs_at(-1));
    --budget;
    int dir = down < e ? -1 : +1;
    if (dir < 0) { k = -1; e = down; }
    while (budget > 0) {
      double next = evaluate(name, start, qs_at(k + dir));
      --budget;
      if (!(next < e)) break;
      k += dir;
      e = next;
    }
  }

  // Small sets have many local minima and cost little: more seeded random starts, each at
  // the best qs found so far.
  if (n <= s.extra_seeds_max_n && n <= s.random_start_max_n)
    for (uint32_t i = 1; i <= s.extra_seeds; ++i)
      evaluate("random:" + std::to_string(s.seed + i), random_points(n, s.seed + i), result.best.qs);

  result.seconds = since(t0);
  return result;
}

}  // namespace sbn
