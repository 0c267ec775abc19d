#pragma once
// The eq. 4 descent of energy_descent.h for large N, on the near-linear pair sum
// (fast_chord_sum.h): L-BFGS on the approximate sum, whose structure is rebuilt (and L-BFGS
// restarted) whenever some point has moved `rebuild_spacings` mean spacings since the last
// build. The final energy is computed once with the exact O(N^2) sum. docs/scaling.md
// measures it against the exact descent.
#include <cstdint>

#include "simulation/energy_descent.h"
#include "simulation/fast_chord_sum.h"

namespace sbn {

struct FastDescentSettings {
  DescentSettings descent;        // iteration limit (over all rebuilds), stall rule, memory
  FastChordSettings sum;          // the accuracy of the approximate sum
  double rebuild_spacings = 2.0;  // rebuild once a point moved this far (mean spacing sqrt(4 pi / N))
  bool exact_check = true;        // end with one exact evaluation (energy_after); else energy_after
                                  // is the approximate sum's and the caller checks
};

struct FastDescentResult : DescentResult {
  uint32_t builds = 0;             // structures built (1 + rebuilds)
  double approx_energy_after = 0;  // E_N from the approximate sum at the end
  double exact_check_seconds = 0;  // the one exact energy evaluation
};

// energy_before and gradient_rms come from the approximate sum, energy_after from the exact
// one (the single O(N^2) evaluation) if exact_check. Throws std::invalid_argument for fewer than 2 points or bad
// settings. E_N (eq. 4) from the approximate sum: for comparisons with a wide margin at large N.
double energy_fast(const Points& points, const FastChordSettings& settings = {});

FastDescentResult descend_energy_fast(const Points& start, const FastDescentSettings& settings);

}  // namespace sbn
