#include "tuner.h"

#include <chrono>
#include <cmath>
#include <algorithm>
#include <map>

#include "metrics/energy.h"
#include "sets/basic_sets.h"
#include "simulation/gpu_simulation.h"

namespace sbn {

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
}  // namespace

TuneResult tune_size(const Device& device, uint32_t n, const TuneSettings& s,
                     const std::function<void(const Candidate&)>& progress) {
  auto t0 = Clock::now();
  TuneResult result;
  result.best.energy = INFINITY;

  std::vector<std::pair<std::string, Points>> starts = {{"fibonacci", fibonacci_points(n)}};
  if (n <= s.random_start_max_n)
    starts.push_back({"random:" + std::to_string(s.seed), random_points(n, s.seed)});

  for (const auto& [start_name, start] : starts) {
    // Search in log qs around the default: try the default, then its neighbours a factor
    // sqrt(2) away, and keep walking in the direction that improved.
    std::map<int, double> energy_at;  // step k -> energy of qs = default * sqrt(2)^k
    auto evaluate = [&](int k) {
      if (energy_at.count(k)) return energy_at[k];
      auto tc = Clock::now();
      SimParams p;
      p.law = s.law;
      p.qs = default_qs(n, s.law) * std::pow(std::sqrt(2.0), k);
      p.max_iterations = s.max_iterations;
      p.tolerance = s.tolerance;
      GpuSimulation sim(device, p, start);
      uint32_t iterations = 0;
      std::string stop = "iteration-limit";
      double e_prev = energy(start), e_now = e_prev;
      Points pts = start;
      while (iterations < p.max_iterations) {
        RunResult r = sim.run(std::min(s.check_every, p.max_iterations - iterations));
        iterations += r.iterations;
        pts = sim.positions();
        e_now = energy(pts);
        if (r.reason == StopReason::Converged) { stop = "converged"; break; }
        if ((e_prev - e_now) < s.plateau * e_now) { stop = "plateau"; break; }
        e_prev = e_now;
      }
      Candidate c{start_name, p.qs, iterations, stop, e_now, since(tc)};
      result.tried.push_back(c);
      if (c.energy < result.best.energy) {
        result.best = c;
        result.points = std::move(pts);
      }
      progress(c);
      return energy_at[k] = c.energy;
    };
    uint32_t budget = s.steps_per_start;
    int k = 0;
    double e = evaluate(0);
    --budget;
    if (budget == 0) continue;
    double down = evaluate(-1);
    --budget;
    int dir = down < e ? -1 : +1;
    if (dir < 0) { k = -1; e = down; }
    while (budget > 0) {
      double next = evaluate(k + dir);
      --budget;
      if (!(next < e)) break;
      k += dir;
      e = next;
    }
  }
  result.seconds = since(t0);
  return result;
}

}  // namespace sbn
