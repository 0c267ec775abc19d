// sbn-gen's default pipeline (below N = 16: 4 seeded starts, each dynamics to the energy
// plateau then the eq. 4 descent, the lowest kept) reaches the same minimum for N = 2..12
// from every one of 10 seeds, with pair dots within 1e-6 of the known optima.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "hard_cases.h"
#include "metrics/energy.h"
#include "sets/basic_sets.h"
#include "simulation/energy_descent.h"
#include "simulation/gpu_simulation.h"
#include "simulation/run_to_plateau.h"
#include "support/vulkan_test.h"

namespace sbn {
namespace {

class DefaultRun : public test::VulkanTest {};

TEST_F(DefaultRun, TinyNReachesTheOptimumFromEverySeed) {
  for (uint32_t n = 2; n <= 12; ++n) {
    std::vector<double> energies;
    double worst_dot = 0;
    for (uint64_t seed = 1; seed <= 10; ++seed) {
      // sbn-gen's pipeline: kTinyNStarts seeded starts, each dynamics then descent, lowest kept.
      Points x;
      double e = INFINITY;
      for (uint32_t k = 0; k < kTinyNStarts; ++k) {
        GpuSimulation sim(device(), SimParams{}, random_points(n, start_seed(seed, k)));
        run_to_plateau(sim, PlateauRule{});
        Points y = descend_energy(sim.positions(), DescentSettings{}).points;
        if (energy(y) < e) e = energy(y), x = y;
      }
      energies.push_back(e);
      double err = hard::dot_error(x);
      if (std::isfinite(err)) {
        worst_dot = std::max(worst_dot, err);
        EXPECT_LE(err, 1e-6) << "N=" << n << " seed " << seed;
      }
    }
    double best = *std::min_element(energies.begin(), energies.end());
    for (size_t k = 0; k < energies.size(); ++k)
      EXPECT_LE(energies[k] - best, 1e-7 * best) << "N=" << n << " seed " << k + 1 << " ended in another minimum";
    std::printf("[ measure ] N=%u: E=%.12e over 10 seeds, max |dot - ideal| %.2e\n", n, best, worst_dot);
  }
}

}  // namespace
}  // namespace sbn
