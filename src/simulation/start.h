#pragma once
// The start both engines simulate: prepare_start() checks the given points and jitters
// degenerate starts (coincident points, all points on one great circle), deterministically.
// docs/numerics.md says why.
#include <cstdint>
#include <string>

#include "sets/point_set.h"

namespace sbn {

// Pairs closer than this (chord, rad) count as coincident; a start whose points all lie
// within this of one great circle (N >= 4) counts as planar.
inline constexpr double kStartResolution = 1e-6;

struct StartReport {
  uint32_t close_points = 0;  // points that had a neighbour closer than kStartResolution
  bool great_circle = false;  // N >= 4 and all points within kStartResolution of a great circle
  uint32_t jittered = 0;      // points moved (all of them for a great circle)
  uint32_t rounds = 0;        // jitter rounds run (0: start used as given)
  double jitter = 0.0;        // radius of the tangent offset, rad
  bool changed() const { return rounds > 0; }
};

// The start both engines simulate: the given points (renormalised only if |x|^2 is off 1 by
// more than 1e-6, so float32 inputs pass bit for bit), unless the start is degenerate.
// Coincident points (chord < kStartResolution, including exact duplicates, which the force
// cannot separate: x_j x x_i = 0) are each moved by a deterministic pseudo-random tangent
// offset of radius start_jitter(N); if the points all lie on one great circle (N >= 4, an
// equilibrium the dynamics cannot leave) every point is. The offsets depend only on the
// point index and the round, so the same start always gives the same bits. Re-checked after
// each round (at most 4). Throws std::invalid_argument for N < 2, a non-finite coordinate or
// a zero vector, and std::runtime_error if 4 rounds leave the start degenerate.
Points prepare_start(const Points& start, StartReport* report = nullptr);
// max(1e-4, 10 * kStartResolution * sqrt(N)) rad: far above float32 resolution, and wide
// enough that N points jittered from one spot are rarely closer than kStartResolution.
double start_jitter(uint32_t n);
// One line for logs, e.g. "start: 12 coincident points; 12 points jittered by up to
// 1.0e-04 rad (1 round)".
std::string describe(const StartReport& r);

}  // namespace sbn
