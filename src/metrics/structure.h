#pragma once
// Structure measures: does a point set carry global order (a lattice, a construction's
// axis, the trace of its start) beyond the local evenness every good set has?
// Definitions, calibration and thresholds: docs/structure.md.
#include <cstdint>
#include <string>
#include <vector>

#include "sets/point_set.h"

namespace sbn {

// The band of degrees l around the blue-noise ring where roughness is measured:
// [0.5, 1.4] x 1.9 sqrt(N) (the ring peak of equilibrium sets sits near 1.9 sqrt(N)).
struct SpectrumBand {
  uint32_t lo = 0, hi = 0;
};
SpectrumBand roughness_band(size_t n);

// Median over the band of |second difference of ln P(l)|. Constructions (Fibonacci,
// Hammersley, LP, Sobol) put their power into isolated spikes: rough. Random points and
// sets relaxed from random starts have a smooth spectrum. Rotation invariant.
double spectral_roughness(const Points& points);
double spectral_roughness(const std::vector<double>& spectrum, size_t n);

// Share of the k-nearest-neighbour pairs of `now` that were also k-nearest-neighbour pairs
// of `start` (same indices), above chance: (kept - c) / (1 - c) with c = k / (N - 1), the
// share two unrelated sets have in common. 1 for an unmoved set, ~0 for unrelated ones.
double neighbour_memory(const Points& now, const Points& start, uint32_t k = 6);

// Fraction of points whose antipode is also in the set, to within 1% of the mean spacing
// sqrt(4 pi / N): 1 for a centrally symmetric set, ~0 otherwise. Reported, not judged:
// some optima are centrally symmetric (docs/structure.md).
double antipodal_fraction(const Points& points);

// Thresholds, calibrated in docs/structure.md. The roughness is judged only from N = 512 on:
// below it the band holds too few degrees, random points reach 0.8, and small optima with
// exact symmetries have zeros in P(l) (there only the start's trace is judged).
inline constexpr double kMaxSpectralRoughness = 0.55;
inline constexpr size_t kMinRoughnessN = 512;
// Sets relaxed from random starts keep 0.66-0.78 of their start's neighbour pairs above
// chance, relaxed Fibonacci lattices 0.87 and more (docs/structure.md).
inline constexpr double kMaxNeighbourMemory = 0.8;

struct StructureReport {
  double roughness = 0;
  bool roughness_judged = false;  // N >= kMinRoughnessN
  double memory = -1;             // < 0: no start given
  double antipodal = 0;           // antipodal_fraction
  bool structured = false;
  std::string verdict;  // "structure-free", "undecided ...", or what flagged it
};

// start may be empty (then memory is not measured).
StructureReport measure_structure(const Points& points, const Points& start = {});

}  // namespace sbn
