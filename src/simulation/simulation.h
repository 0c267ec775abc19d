#pragma once
// One interface for the two engines of the paper's dynamics: GpuSimulation (float32 on a
// Vulkan device, gpu_simulation.h) and CpuSimulation (the double-precision twin, cpu_twin.h).
// Callers that only run, read positions and report pick one with make_simulation().
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "sets/point_set.h"
#include "simulation/params.h"
#include "simulation/start.h"

namespace sbn {

class Device;

class Simulation {
 public:
  virtual ~Simulation() = default;
  // Runs up to `iterations` more iterations, stopping early once an iteration moved no
  // particle more than the tolerance; can be called again to continue.
  virtual RunResult run(uint32_t iterations) = 0;
  virtual Points positions() const = 0;
  virtual std::vector<glm::dvec3> accelerations() const = 0;
  virtual double qs() const = 0;        // the charge in use: run_qs(params, N)
  virtual double antipode() const = 0;  // the antipode radius in use (0: off)
  virtual const StartReport& start_report() const = 0;
  virtual std::string engine_name() const = 0;  // the device's name, or "cpu-twin (double)"
};

// What both engines do before anything else (before any device buffer): validate() the
// parameters, prepare_start() the points, and work out the charge and antipode radius.
struct RunSetup {
  SimParams params;
  Points start;  // as prepare_start() returned it
  StartReport report;
  double qs = 0.0, antipode = 0.0;
};
RunSetup set_up_run(const SimParams& params, const Points& start);

enum class Engine { Gpu, Cpu };
// "gpu" or "cpu"; throws std::invalid_argument naming the choices.
Engine parse_engine(std::string_view text);

// A GpuSimulation on *device (which must outlive it), or a CpuSimulation (device unused,
// may be null), with each engine's defaults.
std::unique_ptr<Simulation> make_simulation(Engine engine, const Device* device, const SimParams& params,
                                            const Points& start);

}  // namespace sbn
