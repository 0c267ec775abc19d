#pragma once
// Parameters of the paper's particle simulation (Wong & Wong 2018, Algorithm 1).
#include <cstdint>
#include <string>
#include <string_view>

namespace sbn {

// Force laws. The value is the shader's specialization constant.
enum class Law : uint32_t {
  InverseSquare = 0,  // eq. 2: w = 1/theta^2
  Cosine = 1,         // eq. 3 restricted to the near hemisphere: w = max(cos theta, 0)
  CosineAll = 2,      // eq. 3 taken literally over all pairs: w = cos theta (antipode-blind)
};

std::string_view law_name(Law law);
// Parses "inverse-square", "cosine" or "cosine-all"; throws std::invalid_argument.
Law parse_law(std::string_view text);

struct SimParams {
  Law law = Law::InverseSquare;
  double qs = 0.0;          // charge; 0 = default_qs(N, law)
  double dt = 1e-3;         // time step (the paper does not give one)
  double max_step = 1.6e-3; // D: max angular displacement per iteration, rad
  double damping = 0.95;    // S: velocity kept per iteration
  uint32_t max_iterations = 2000;
  // Stop once no particle moved more than this (rad) in one iteration; 0 = never.
  double tolerance = 0.0;
};

// The charge used when none is given (see docs/simulation.md for how it was chosen).
double default_qs(uint32_t n, Law law);

// Throws std::invalid_argument naming the bad field.
void validate(const SimParams& p, uint32_t n);

enum class StopReason { IterationLimit, Converged };
std::string_view stop_reason_name(StopReason r);

struct RunResult {
  uint32_t iterations = 0;
  StopReason reason = StopReason::IterationLimit;
  double last_max_step = 0.0;     // rad, max displacement in the last iteration run
  double device_seconds = 0.0;    // time measured on the device (timestamps) or CPU
};

}  // namespace sbn
