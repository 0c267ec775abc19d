// sbn-gen: generates one point set on the unit sphere and writes it as "x y z" lines.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include "cli/args.h"
#include "cli/device_options.h"
#include "metrics/energy.h"
#include "sets/basic_sets.h"
#include "sets/named_sets.h"
#include "sets/point_file.h"
#include "simulation/energy_descent.h"
#include "simulation/run_to_plateau.h"
#include "simulation/simulation.h"

namespace {

const char* kHelp =
    "usage: sbn-gen --method METHOD --n N --out FILE [options]\n"
    "\n"
    "Writes N unit vectors, one 'x y z' line each (9 significant digits), and prints a\n"
    "one-line summary. FILE '-' writes to stdout (the summary then goes to stderr).\n"
    "\n"
    "  --method M           sbn (particle simulation, default), or a peer set: fibonacci,\n"
    "                       random, hammersley, sobol, lp, healpix (N = 12 k^2)\n"
    "  --n N                number of points, 2..1048576\n"
    "  --law L              inverse-square (default), cosine, cosine-all, chord (eq. 4's gradient)\n"
    "  --qs Q               charge (default: depends on N and the law, see docs/simulation.md)\n"
    "  --dt T               time step (default 1e-3)\n"
    "  --max-step D         max angular displacement per iteration, rad (default 1.6e-3)\n"
    "  --damping S          velocity kept per iteration (default 0.95)\n"
    "  --iterations K       iteration limit of the dynamics (default 4000)\n"
    "  --tolerance TOL      stop once no point moves more than TOL rad in an iteration\n"
    "                       (default 1e-6; 0 disables)\n"
    "  --plateau REL        ... or once 200 iterations lowered eq. 4 by less than REL,\n"
    "                       relative (default 1e-4; 0 disables). With both 0, all K run\n"
    "  --descent-iterations K  then descend eq. 4 itself in double precision (L-BFGS) for\n"
    "                       at most K iterations (default 3000; 0: the paper's dynamics only)\n"
    "  --init I             random (default), fibonacci, or a point file\n"
    "  --seed S             seed of the random start / random method (default 1); below\n"
    "                       N = 16 a random start is 4 seeded starts, the lowest energy kept\n"
    "  --engine E           gpu (Vulkan, default) or cpu (the double-precision twin)\n";

int gen(int argc, char** argv) {
  using namespace sbn;
  std::set<std::string> options = {"method",
                                   "n",
                                   "law",
                                   "qs",
                                   "dt",
                                   "max-step",
                                   "damping",
                                   "iterations",
                                   "tolerance",
                                   "plateau",
                                   "descent-iterations",
                                   "init",
                                   "seed",
                                   "out",
                                   "engine"};
  std::set<std::string> flags = {"help"};
  add_device_options(options, flags);
  Args args(argc, argv, options, flags);
  if (answered_help_or_devices(args, kHelp)) return 0;

  std::string method = args.get("method", "sbn");
  auto peers = named_set_methods();
  if (method != "sbn" && std::find(peers.begin(), peers.end(), method) == peers.end()) {
    std::string names = "sbn";
    for (const auto& m : peers) names += ", " + m;
    throw UsageError("unknown --method '" + method + "' (expected one of " + names + ")");
  }
  if (!args.has("n")) throw UsageError("--n is required");
  uint32_t n = uint32_t(args.integer("n", 0, 2, 1u << 20));
  if (!args.has("out")) throw UsageError("--out is required");
  std::string out = args.get("out", "");
  uint64_t seed = args.integer("seed", 1, 0, UINT64_MAX);

  SimParams p;
  p.law = parse_law(args.get("law", "inverse-square"));
  p.qs = args.number("qs", 0.0, 0.0, 1e12);
  p.dt = args.number("dt", p.dt, kMinDt, kMaxDt);
  p.max_step = args.number("max-step", p.max_step, 1e-12, kMaxStep);
  p.damping = args.number("damping", p.damping, 0.0, 1.0);
  p.tolerance = args.number("tolerance", 1e-6, 0.0, 1.0);
  PlateauRule rule;
  rule.max_iterations = uint32_t(args.integer("iterations", rule.max_iterations, 0, 100000000));
  rule.plateau = args.number("plateau", rule.plateau, 0.0, 1.0);
  DescentSettings descent;
  descent.max_iterations = uint32_t(args.integer("descent-iterations", descent.max_iterations, 0, 100000000));
  const Engine engine = parse_engine(args.get("engine", "gpu"));  // std::invalid_argument: exit 2
  if (args.has("qs") && !(p.qs > 0.0)) throw UsageError("--qs must be > 0");
  validate(p, n);

  auto t0 = std::chrono::steady_clock::now();
  Points points;
  std::string summary;
  char buf[512];
  if (method != "sbn") {
    points = generate_named_set(method, n, seed);
    double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::snprintf(buf, sizeof buf, "method=%s N=%u energy=%.6e wall=%.3fs", method.c_str(), n, energy(points), secs);
    summary = buf;
  } else {
    std::string init = args.get("init", "random");
    Points start = init == "random"      ? random_points(n, seed)
                   : init == "fibonacci" ? fibonacci_points(n)
                                         : read_point_file(init);
    if (start.size() != n)
      throw UsageError("--init file '" + init + "' holds " + std::to_string(start.size()) + " points, --n is " +
                       std::to_string(n));
    // Below kTinyN, random starts: several seeded starts, the lowest final energy kept.
    const uint32_t starts = init == "random" && n < kTinyN ? kTinyNStarts : 1;
    PlateauRun run;
    double dynamics_energy = 0, best = INFINITY;
    char stage2[160] = " descent=off";
    auto one_start = [&](Simulation& sim) {
      if (sim.start_report().jittered) std::fprintf(stderr, "sbn-gen: %s\n", describe(sim.start_report()).c_str());
      PlateauRun this_run = run_to_plateau(sim, rule);
      Points pts = sim.positions();
      char this_stage2[160] = " descent=off";
      if (descent.max_iterations > 0) {
        DescentResult d = descend_energy(pts, descent);
        pts = d.points;
        std::snprintf(this_stage2, sizeof this_stage2, " descent_iterations=%u descent_stop=%s", d.iterations,
                      d.stop.c_str());
      }
      double e = energy(pts);
      if (e < best) {
        best = e, points = std::move(pts), run = this_run, dynamics_energy = this_run.energy;
        std::snprintf(stage2, sizeof stage2, "%s", this_stage2);
      }
    };
    auto start_k = [&](uint32_t k) { return k == 0 ? start : random_points(n, start_seed(seed, k)); };
    std::string device_name;
    double qs = 0;
    DeviceSession s;
    if (engine == Engine::Gpu) s = open_device(args);
    for (uint32_t k = 0; k < starts; ++k) {
      std::unique_ptr<Simulation> sim = make_simulation(engine, s.device.get(), p, start_k(k));
      one_start(*sim);
      qs = sim->qs();
      device_name = sim->engine_name();
    }
    const RunResult& r = run.run;
    if (starts > 1) {
      size_t len = std::strlen(stage2);
      std::snprintf(stage2 + len, sizeof stage2 - len, " starts=%u", starts);
    }
    double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::snprintf(buf, sizeof buf,
                  "method=sbn N=%u law=%s qs=%g dt=%g iterations=%u stop=%s last_step=%.3e "
                  "dynamics_energy=%.6e%s energy=%.6e wall=%.3fs device_time=%.3fs device=\"%s\"",
                  n, std::string(law_name(p.law)).c_str(), qs, p.dt, r.iterations, run.stop.c_str(), r.last_max_step,
                  dynamics_energy, stage2, energy(points), secs, r.device_seconds, device_name.c_str());
    summary = buf;
  }
  if (out == "-") {
    for (const auto& q : points) std::printf("%.9g %.9g %.9g\n", float(q.x), float(q.y), float(q.z));
    std::fprintf(stderr, "%s\n", summary.c_str());
  } else {
    write_point_file(out, points);
    std::printf("%s\n", summary.c_str());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return sbn::run_tool("sbn-gen", gen, argc, argv); }
