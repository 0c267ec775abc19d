#pragma once
// The last bake stage: descends eq. 4 itself, in double precision on the CPU, from the
// set the paper's dynamics left. The dynamics stop at the equilibrium of their own force
// law (1/theta^2), which is not the minimum of eq. 4; this stage moves the set to a local
// minimum of E_N. L-BFGS (liblbfgs) on free 3-vectors y_i with x_i = y_i / |y_i|, so no
// constraint handling is needed. docs/baking.md has the stop rule and measurements.
#include <cstdint>
#include <functional>
#include <string>

#include "sets/point_set.h"

namespace sbn {

struct DescentSettings {
  uint32_t max_iterations = 3000;
  // Stop once 10 iterations lowered E_N by less than this, relative. Below ~1e-12 the test
  // meets double-precision rounding of the pair sum, and the line search ends the run.
  double energy_stall = 1e-10;
  uint32_t memory = 30;  // L-BFGS correction pairs: more converges faster on the soft modes
  // Called after every iteration with (iteration, E_N, seconds since the start), if set.
  std::function<void(uint32_t, double, double)> on_iteration;
};

struct DescentResult {
  Points points;             // unit vectors
  uint32_t iterations = 0;   // L-BFGS iterations
  uint32_t evaluations = 0;  // energy + gradient evaluations
  std::string stop;          // "converged", "iteration-limit" or "precision-limit"
  double energy_before = 0, energy_after = 0;
  double gradient_rms = 0;  // rms tangential gradient of E^2 per point, at the end
  double seconds = 0;
};

// Throws std::invalid_argument for fewer than 2 points.
DescentResult descend_energy(const Points& start, const DescentSettings& settings = {});

// Tangential gradient of E^2 (eq. 4 squared) at each point, in double: zero at a critical point.
Points energy_gradient(const Points& points);

}  // namespace sbn
