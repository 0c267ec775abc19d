#pragma once
// Runs the paper's dynamics in chunks and stops on what matters: the energy gain (eq. 4)
// per chunk, as well as the engine's own step tolerance and the iteration limit. Works with
// both engines (GpuSimulation, CpuSimulation). The rule is documented in docs/simulation.md.
#include <algorithm>
#include <string>

#include "metrics/energy.h"
#include "simulation/params.h"

namespace sbn {

struct PlateauRule {
  uint32_t max_iterations = 4000;
  uint32_t check_every = 200;
  double plateau = 1e-4;  // stop once a chunk lowered E_N by less than this, relative; 0: never
};

struct PlateauRun {
  RunResult run;                         // iterations and device time summed over the chunks
  std::string stop = "iteration-limit";  // or "converged" (step tolerance) or "plateau"
  double energy = 0;                     // E_N at the end
};

template <class Simulation>
PlateauRun run_to_plateau(Simulation& sim, const PlateauRule& rule) {
  PlateauRun out;
  double e_prev = energy(sim.positions());
  out.energy = e_prev;
  while (out.run.iterations < rule.max_iterations) {
    uint32_t left = rule.max_iterations - out.run.iterations;
    RunResult c = sim.run(rule.plateau > 0 ? std::min(rule.check_every, left) : left);
    out.run.iterations += c.iterations;
    out.run.reason = c.reason;
    out.run.last_max_step = c.last_max_step;
    out.run.device_seconds += c.device_seconds;
    out.energy = energy(sim.positions());
    if (c.reason == StopReason::Converged) {
      out.stop = "converged";
      break;
    }
    if (rule.plateau > 0 && e_prev - out.energy < rule.plateau * out.energy) {
      out.stop = "plateau";
      break;
    }
    e_prev = out.energy;
  }
  return out;
}

}  // namespace sbn
