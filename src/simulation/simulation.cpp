#include "simulation/simulation.h"

#include <stdexcept>

#include "simulation/cpu_twin.h"
#include "simulation/gpu_simulation.h"

namespace sbn {

RunSetup set_up_run(const SimParams& params, const Points& start) {
  RunSetup s;
  const uint32_t n = uint32_t(start.size());
  validate(params, n);
  s.params = params;
  s.start = prepare_start(start, &s.report);
  s.qs = run_qs(params, n);
  s.antipode = antipode_radius(params, n, s.qs);
  return s;
}

Engine parse_engine(std::string_view text) {
  if (text == "gpu") return Engine::Gpu;
  if (text == "cpu") return Engine::Cpu;
  throw std::invalid_argument("unknown engine '" + std::string(text) + "' (gpu or cpu)");
}

std::unique_ptr<Simulation> make_simulation(Engine engine, const Device* device, const SimParams& params,
                                            const Points& start) {
  if (engine == Engine::Cpu) return std::make_unique<CpuSimulation>(params, start);
  if (!device) throw std::invalid_argument("the gpu engine needs a Vulkan device");
  return std::make_unique<GpuSimulation>(*device, params, start);
}

}  // namespace sbn
