#pragma once
// Every scalar quality metric of a point set in one pass, for sbn-eval and comparisons.
#include <cstdint>
#include <vector>

#include "metrics/cap_discrepancy.h"
#include "metrics/covering.h"
#include "metrics/integration.h"
#include "metrics/separation.h"

namespace sbn {

struct QualityOptions {
  uint32_t cap_centres = 1024;  // cap discrepancy: centres tried (every height is tried)
  uint32_t rotations = 32;      // integration errors: random rotations averaged over
  uint64_t seed = 1;            // for the rotations
};

struct QualityReport {
  size_t n;
  double energy;             // eq. 4 of the paper
  double energy_ratio;       // energy / (0.8936 N^-3/4)
  Separation separation;     // radians
  double separation_scaled;  // separation * sqrt(N)
  Covering covering;         // radians
  double covering_scaled;    // covering radius * sqrt(N)
  double mesh_ratio;         // covering / (separation / 2)
  CapDiscrepancy cap;
  std::vector<IntegrationError> integration;
};

// The metric functions expect unit vectors; this renormalises its input (in double) first.
QualityReport evaluate_quality(const Points& points, const QualityOptions& options = {});

}  // namespace sbn
