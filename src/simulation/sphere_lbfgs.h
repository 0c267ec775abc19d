#pragma once
// L-BFGS (liblbfgs) over points on the unit sphere, shared by the eq. 4 descent and the
// progressive descent: free 3-vectors y_i with x_i = y_i / |y_i|, so no constraint handling is
// needed; the objective sees unit vectors and gives its gradient in x.
#include <cstdint>
#include <functional>
#include <string>

#include "sets/point_set.h"
#include "simulation/chord_sum.h"

namespace sbn {

// F at the unit vectors `unit`; writes dF/dx_i into `grad` (it may reuse grad as scratch).
using SphereObjective = std::function<double(const Soa& unit, Soa& grad)>;

struct SphereLbfgsSettings {
  uint32_t max_iterations = 3000;
  uint32_t memory = 30;  // correction pairs
  double delta = 1e-10;  // stop once `past` iterations lowered F by less than this, relative
  int past = 10;
  size_t frozen = 0;  // the first `frozen` points do not move
  std::function<void(uint32_t iteration, double f, double seconds)> on_iteration;  // if set
  // If set and true after an iteration, the run ends there with stop "interrupted" (the caller
  // wants to change the objective, e.g. rebuild an approximation).
  std::function<bool()> interrupt;
};

struct SphereLbfgsResult {
  Points points;  // unit vectors
  uint32_t iterations = 0, evaluations = 0;
  std::string stop;  // "converged", "iteration-limit", "precision-limit" or "interrupted"
};

// Throws std::runtime_error naming `who` if liblbfgs fails otherwise.
SphereLbfgsResult minimize_on_sphere(const Points& start, const SphereObjective& objective,
                                     const SphereLbfgsSettings& settings, const std::string& who);

}  // namespace sbn
