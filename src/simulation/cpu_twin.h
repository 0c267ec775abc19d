#pragma once
// Double-precision reference of the simulation: the same force laws and the same
// integrator as shaders/accel.comp and shaders/move.comp, used to check them.
#include <limits>
#include <vector>

#include "sets/point_set.h"
#include "simulation/params.h"
#include "simulation/simulation.h"

namespace sbn {

// a_i = qs^2 * sum_{j != i} w(theta_ij) * normalize(x_j x x_i), theta from atan2(|x_j x x_i|, x_j.x_i).
// Inverse-square law with antipode > 0 (antipode_radius()): w / sin(theta) becomes
// w / max(sin(theta), -cos(theta) * antipode). |a_i| capped at `cap` (the runs pass
// acceleration_cap(params)). Pairs with |x_j x x_i|^2 <= kMinSin2 (the particle itself,
// coincident or antipodal points) have no usable axis and contribute nothing.
std::vector<glm::dvec3> cpu_accelerations(const Points& x, Law law, double qs,
                                          double cap = std::numeric_limits<double>::infinity(), double antipode = 0.0);

// Rotates x about the axis d by the angle |d| (Rodrigues, with series for sin and cos so
// the shader and the twin agree), then renormalises.
glm::dvec3 rotate_by_axis(const glm::dvec3& x, const glm::dvec3& d);

class CpuSimulation : public Simulation {
 public:
  // set_up_run() first: bad parameters or starts throw, degenerate starts are jittered.
  CpuSimulation(const SimParams& params, const Points& start);
  // Runs up to `iterations` more iterations of Algorithm 1, stopping early once an
  // iteration moves no particle more than the tolerance; can be called again to continue.
  RunResult run(uint32_t iterations) override;
  Points positions() const override { return x_; }
  std::vector<glm::dvec3> accelerations() const override { return a_; }
  const StartReport& start_report() const override { return start_report_; }
  double qs() const override { return qs_; }
  double antipode() const override { return antipode_; }
  std::string engine_name() const override { return "cpu-twin (double)"; }

 private:
  explicit CpuSimulation(RunSetup setup);

  SimParams p_;
  double qs_, antipode_;
  StartReport start_report_;
  Points x_;
  std::vector<glm::dvec3> w_, a_;
  double last_max_step_;
};

}  // namespace sbn
