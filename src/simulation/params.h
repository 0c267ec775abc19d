#pragma once
// Parameters of the paper's particle simulation (Wong & Wong 2018, Algorithm 1), the values
// derived from them (charge, antipode radius, acceleration cap) and validate(), which both
// engines run before anything else. The starting points are checked in start.h.
// docs/numerics.md says why each guard exists.
#include <cstdint>
#include <string>
#include <string_view>

#include "simulation/laws.h"

namespace sbn {

struct SimParams {
  Law law = Law::InverseSquare;
  double qs = 0.0;           // charge; 0 = default_qs(N, law)
  double dt = 1e-3;          // time step (the paper does not give one)
  double max_step = 1.6e-3;  // D: max angular displacement per iteration, rad
  double damping = 0.95;     // S: velocity kept per iteration
  // Stop once no particle moved more than this (rad) in one iteration; 0 = never.
  double tolerance = 0.0;
  // Inverse-square law only: pairs within this radius (in sin theta) of the antipode get
  // their weight scaled by about sin(theta)/radius, which rounds off the kink of the
  // potential there (docs/numerics.md). < 0: automatic, on for N < kTinyN only; 0: off.
  double antipode_radius = -1.0;
};

// Below this N the known optima (octahedron, icosahedron, bipyramids) hold exactly
// antipodal pairs; such runs get their own charge and the antipode rounding.
inline constexpr uint32_t kTinyN = 16;
// Below kTinyN a run is cheap and the energy has several minima (N = 4: the square; N = 10:
// a second one 5.7e-5 above the best), so sbn-gen tries this many seeded starts and keeps
// the lowest energy; start k uses start_seed(seed, k).
inline constexpr uint32_t kTinyNStarts = 4;
inline uint64_t start_seed(uint64_t seed, uint32_t k) { return seed + uint64_t(k) * 0x9E3779B97F4A7C15ull; }
inline constexpr double kTinyQs = 30.0;

// The charge used when none is given: large_n_qs(N) for N >= kTinyN (see
// docs/simulation.md for how it was chosen), kTinyQs below (docs/numerics.md).
double default_qs(uint32_t n, Law law);
// 10 (1024/N)^0.625, the default charge for N >= kTinyN (probe.cpp also tries it below).
double large_n_qs(uint32_t n);
// The charge a run uses: p.qs, or default_qs(N, p.law) when p.qs is 0.
double run_qs(const SimParams& p, uint32_t n);

// The antipode radius a run uses (see SimParams::antipode_radius): the given one, or for
// the automatic setting (qs dt)^2 clamped to [1e-5, 1e-2] when N < kTinyN and the law is
// inverse-square, else 0. (qs dt)^2 keeps the rounded well's stiffness times dt^2 at
// 1/pi^2, well inside the integrator's stable range.
double antipode_radius(const SimParams& p, uint32_t n, double qs);
// (qs dt)^2 clamped to [kMinAntipodeRadius, kMaxAntipodeRadius]: the automatic radius.
inline constexpr double kMinAntipodeRadius = 1e-5, kMaxAntipodeRadius = 1e-2;
double rounded_antipode_radius(double qs, double dt);

// Ranges validate() accepts: qs^2 and the products below must stay finite in float32.
inline constexpr double kMaxQs = 1e15;
inline constexpr double kMinDt = 1e-12, kMaxDt = 1e6;
// Largest D (max_step) validate() accepts: the series for sin and 1 - cos in the rotation
// (cpu_twin.cpp, sim_common.glsl) are exact to 1e-9 up to this angle, rad.
inline constexpr double kMaxStep = 0.25;

// Throws std::invalid_argument naming the bad field.
void validate(const SimParams& p, uint32_t n);

// ---- Numerical guards shared by the shaders and the CPU twin (docs/numerics.md) ----
// Pairs with |x_j x x_i|^2 <= kMinSin2 (closer than 1e-12 rad to each other or to the
// antipode) have no usable axis and contribute nothing, like an exact zero; above it every
// float32 weight is finite. The shaders' MIN_S2 (shaders/sim_interface.h) is this value in
// float32, which gpu_simulation.cpp static_asserts.
inline constexpr double kMinSin2 = 1e-24;
// |a| is capped at kAccelCapSteps * D / dt^2, where the a dt^2/2 term of one move is already
// 5e6 times the step limit D (the move saturates at D either way); keeps every float32
// product in both shaders finite for any valid qs, dt and N.
inline constexpr double kAccelCapSteps = 1e7;
double acceleration_cap(const SimParams& p);

enum class StopReason { IterationLimit, Converged };
std::string_view stop_reason_name(StopReason r);

struct RunResult {
  uint32_t iterations = 0;
  StopReason reason = StopReason::IterationLimit;
  double last_max_step = 0.0;   // rad, max displacement in the last iteration run
  double device_seconds = 0.0;  // time measured on the device (timestamps) or CPU
};

}  // namespace sbn
