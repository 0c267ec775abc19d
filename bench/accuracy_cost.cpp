// sbn-accuracy-cost: what accuracy costs in time. For each N, law, start (random or
// spherical Fibonacci) and engine (float32 on the Vulkan device, double on the CPU twin),
// runs the simulation to a series of checkpoints and records energy (eq. 4) against
// iterations and seconds. Writes a CSV for plotting and a markdown summary.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "cli/args.h"
#include "cli/device_options.h"
#include "metrics/energy.h"
#include "sets/basic_sets.h"
#include "simulation/simulation.h"
#include "util/atomic_file.h"
#include "util/conjectured_optimum.h"

namespace {

using namespace sbn;
using Clock = std::chrono::steady_clock;

struct Sample {
  uint32_t n;
  std::string law, start, engine;
  uint32_t iterations;
  double seconds, energy;
};

// Runs one engine through the checkpoints.
void trace(Simulation& sim, const std::vector<uint32_t>& checkpoints, uint32_t limit, Sample base,
           std::vector<Sample>& out) {
  double seconds = 0;
  uint32_t done = 0;
  base.iterations = 0;
  base.seconds = 0;
  base.energy = energy(sim.positions());
  out.push_back(base);
  for (uint32_t c : checkpoints) {
    if (c > limit) break;
    auto t = Clock::now();
    sim.run(c - done);
    seconds += std::chrono::duration<double>(Clock::now() - t).count();
    done = c;
    base.iterations = c;
    base.seconds = seconds;
    base.energy = energy(sim.positions());
    out.push_back(base);
    std::fprintf(stderr, "N=%u %s %s %s it=%u %.2fs E=%.6e\n", base.n, base.law.c_str(), base.start.c_str(),
                 base.engine.c_str(), c, seconds, base.energy);
  }
}

std::string samples_csv(const std::vector<Sample>& samples) {
  std::string csv = "n,law,start,engine,iterations,seconds,energy,ratio_to_optimum\n";
  char line[256];
  for (const auto& x : samples) {
    std::snprintf(line, sizeof line, "%u,%s,%s,%s,%u,%.4f,%.8e,%.6f\n", x.n, x.law.c_str(), x.start.c_str(),
                  x.engine.c_str(), x.iterations, x.seconds, x.energy, x.energy / conjectured_optimum(x.n));
    csv += line;
  }
  return csv;
}

// Time to reach within x% of the best energy any run reached at that N, one row per run.
std::string samples_markdown(const std::vector<Sample>& samples) {
  char line[256];
  std::map<uint32_t, double> best;
  for (const auto& x : samples)
    if (!best.count(x.n) || x.energy < best[x.n]) best[x.n] = x.energy;
  std::string md =
      "| N | law | start | engine | best E of run | ratio to optimum | within 1% | within 0.1% | within 0.01% |\n"
      "|---|---|---|---|---|---|---|---|---|\n";
  for (size_t i = 0; i < samples.size();) {
    size_t j = i;
    while (j < samples.size() && samples[j].n == samples[i].n && samples[j].law == samples[i].law &&
           samples[j].start == samples[i].start && samples[j].engine == samples[i].engine)
      ++j;
    double run_best = samples[i].energy;
    for (size_t k = i; k < j; ++k) run_best = std::min(run_best, samples[k].energy);
    std::string cells;
    for (double tol : {1e-2, 1e-3, 1e-4}) {
      std::string cell = "not reached";
      for (size_t k = i; k < j; ++k)
        if (samples[k].energy <= best[samples[i].n] * (1 + tol)) {
          std::snprintf(line, sizeof line, "%u it, %.2f s", samples[k].iterations, samples[k].seconds);
          cell = line;
          break;
        }
      cells += " " + cell + " |";
    }
    std::snprintf(line, sizeof line, "| %u | %s | %s | %s | %.6e | %.5f |", samples[i].n, samples[i].law.c_str(),
                  samples[i].start.c_str(), samples[i].engine.c_str(), run_best,
                  run_best / conjectured_optimum(samples[i].n));
    md += line + cells + "\n";
    i = j;
  }
  return md;
}

int bench(int argc, char** argv) {
  std::set<std::string> options = {"sizes", "max-iterations", "twin-pairs", "csv", "markdown"};
  std::set<std::string> flags = {"help"};
  add_device_options(options, flags);
  Args args(argc, argv, options, flags);
  if (args.has("help")) {
    std::printf(
        "usage: sbn-accuracy-cost [--sizes 256,1024,4096] [--max-iterations 1600]\n"
        "       [--twin-pairs 2e9] [--csv FILE] [--markdown FILE] [device options]\n%s",
        kDeviceHelp);
    return 0;
  }
  auto sizes = args.integer_list("sizes", "256,1024,4096", 2, 1u << 20);
  uint32_t max_it = uint32_t(args.integer("max-iterations", 1600, 1, 1000000));
  double twin_pairs = args.number("twin-pairs", 2e9, 0, 1e15);  // pair evaluations the twin may spend per run
  std::vector<uint32_t> checkpoints = {25, 50, 100, 200, 400, 800, 1600, 3200, 6400};

  DeviceSession s = open_device(args);
  std::vector<Sample> samples;
  for (uint32_t n : sizes)
    for (Law law : {Law::InverseSquare, Law::Cosine})
      for (std::string start : {"random", "fibonacci"}) {
        Points x0 = start == "random" ? random_points(n, 1) : fibonacci_points(n);
        SimParams p;
        p.law = law;
        p.tolerance = 0;  // every run goes to every checkpoint
        Sample base{n, std::string(law_name(law)), start, "", 0, 0, 0};
        {
          // lavapipe compiles shaders at the first dispatch: keep it out of the timing.
          auto warm_up = make_simulation(Engine::Gpu, s.device.get(), p, x0);
          warm_up->run(1);
          base.engine = "gpu-float32";
          trace(*make_simulation(Engine::Gpu, s.device.get(), p, x0), checkpoints, max_it, base, samples);
        }
        uint32_t twin_limit = std::min<double>(max_it, twin_pairs / (double(n) * n));
        if (twin_limit >= checkpoints[0]) {
          base.engine = "cpu-double";
          trace(*make_simulation(Engine::Cpu, nullptr, p, x0), checkpoints, twin_limit, base, samples);
        }
      }

  if (args.has("csv")) write_file_atomically(args.get("csv", ""), samples_csv(samples));
  const std::string md = samples_markdown(samples);
  if (args.has("markdown")) write_file_atomically(args.get("markdown", ""), md);
  std::printf("%s", md.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return sbn::run_tool("sbn-accuracy-cost", bench, argc, argv); }
