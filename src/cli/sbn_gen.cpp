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

std::string help() {
  return "usage: sbn-gen --method METHOD --n N --out FILE [options]\n"
         "\n"
         "Writes N unit vectors, one 'x y z' line each (9 significant digits), and prints a\n"
         "one-line summary. FILE '-' writes to stdout (the summary then goes to stderr).\n"
         "\n"
         "  --method M           sbn (particle simulation, default), or a peer set:\n"
         "                       " +
         sbn::joined(sbn::named_set_methods()) +
         "\n"
         "                       (healpix: N = 12 k^2)\n"
         "  --n N                number of points, 2..1048576\n"
         "  --law L              " +
         sbn::law_help() +
         "\n"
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
}

using namespace sbn;

// What the command line asks for, checked.
struct GenRequest {
  std::string method, out, init;
  uint32_t n = 0;
  uint64_t seed = 1;
  SimParams params;
  PlateauRule rule;
  DescentSettings descent;
  Engine engine = Engine::Gpu;
};

GenRequest parse_request(const Args& args) {
  GenRequest q;
  q.method = args.get("method", "sbn");
  auto peers = named_set_methods();
  if (q.method != "sbn" && std::find(peers.begin(), peers.end(), q.method) == peers.end())
    throw UsageError("unknown --method '" + q.method + "' (expected one of sbn, " + joined(peers) + ")");
  if (!args.has("n")) throw UsageError("--n is required");
  q.n = uint32_t(args.integer("n", 0, 2, 1u << 20));
  if (!args.has("out")) throw UsageError("--out is required");
  q.out = args.get("out", "");
  q.seed = args.integer("seed", 1, 0, UINT64_MAX);
  q.init = args.get("init", "random");

  SimParams& p = q.params;
  p.law = parse_law(args.get("law", "inverse-square"));
  p.qs = args.number("qs", 0.0, 0.0, 1e12);
  p.dt = args.number("dt", p.dt, kMinDt, kMaxDt);
  p.max_step = args.number("max-step", p.max_step, 1e-12, kMaxStep);
  p.damping = args.number("damping", p.damping, 0.0, 1.0);
  p.tolerance = args.number("tolerance", 1e-6, 0.0, 1.0);
  q.rule.max_iterations = uint32_t(args.integer("iterations", q.rule.max_iterations, 0, 100000000));
  q.rule.plateau = args.number("plateau", q.rule.plateau, 0.0, 1.0);
  q.descent.max_iterations = uint32_t(args.integer("descent-iterations", q.descent.max_iterations, 0, 100000000));
  q.engine = parse_engine(args.get("engine", "gpu"));  // std::invalid_argument: exit 2
  if (args.has("qs") && !(p.qs > 0.0)) throw UsageError("--qs must be > 0");
  validate(p, q.n);
  return q;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// A named (non-simulated) set and its summary line.
std::string generate_peer(const GenRequest& q, Points& points) {
  auto t0 = std::chrono::steady_clock::now();
  points = generate_named_set(q.method, q.n, q.seed);
  char buf[512];
  std::snprintf(buf, sizeof buf, "method=%s N=%u energy=%.6e wall=%.3fs", q.method.c_str(), q.n, energy(points),
                seconds_since(t0));
  return buf;
}

// The best of the simulated starts so far.
struct BestStart {
  Points points;
  PlateauRun run;
  double energy = INFINITY;
  char stage2[160] = " descent=off";  // the descent's part of the summary
};

// Runs one start to its plateau, descends eq. 4 if asked, and keeps it if it is the lowest.
void run_one_start(Simulation& sim, const GenRequest& q, BestStart& best) {
  if (sim.start_report().jittered) std::fprintf(stderr, "sbn-gen: %s\n", describe(sim.start_report()).c_str());
  PlateauRun this_run = run_to_plateau(sim, q.rule);
  Points pts = sim.positions();
  char this_stage2[160] = " descent=off";
  if (q.descent.max_iterations > 0) {
    DescentResult d = descend_energy(pts, q.descent);
    pts = d.points;
    std::snprintf(this_stage2, sizeof this_stage2, " descent_iterations=%u descent_stop=%s", d.iterations,
                  d.stop.c_str());
  }
  double e = energy(pts);
  if (e < best.energy) {
    best.energy = e, best.points = std::move(pts), best.run = this_run;
    std::snprintf(best.stage2, sizeof best.stage2, "%s", this_stage2);
  }
}

// The particle simulation (several seeded starts below kTinyN) and its summary line.
std::string generate_sbn(const Args& args, const GenRequest& q, Points& points) {
  auto t0 = std::chrono::steady_clock::now();
  const uint32_t n = q.n;
  Points start = q.init == "random"      ? random_points(n, q.seed)
                 : q.init == "fibonacci" ? fibonacci_points(n)
                                         : read_point_file(q.init);
  if (start.size() != n)
    throw UsageError("--init file '" + q.init + "' holds " + std::to_string(start.size()) + " points, --n is " +
                     std::to_string(n));
  // Below kTinyN, random starts: several seeded starts, the lowest final energy kept.
  const uint32_t starts = q.init == "random" && n < kTinyN ? kTinyNStarts : 1;
  BestStart best;
  auto start_k = [&](uint32_t k) { return k == 0 ? start : random_points(n, start_seed(q.seed, k)); };
  std::string device_name;
  double qs = 0;
  DeviceSession s;
  if (q.engine == Engine::Gpu) s = open_device(args);
  for (uint32_t k = 0; k < starts; ++k) {
    std::unique_ptr<Simulation> sim = make_simulation(q.engine, s.device.get(), q.params, start_k(k));
    run_one_start(*sim, q, best);
    qs = sim->qs();
    device_name = sim->engine_name();
  }
  const RunResult& r = best.run.run;
  if (starts > 1) {
    size_t len = std::strlen(best.stage2);
    std::snprintf(best.stage2 + len, sizeof best.stage2 - len, " starts=%u", starts);
  }
  points = std::move(best.points);
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "method=sbn N=%u law=%s qs=%g dt=%g iterations=%u stop=%s last_step=%.3e "
                "dynamics_energy=%.6e%s energy=%.6e wall=%.3fs device_time=%.3fs device=\"%s\"",
                n, std::string(law_name(q.params.law)).c_str(), qs, q.params.dt, r.iterations, best.run.stop.c_str(),
                r.last_max_step, best.run.energy, best.stage2, energy(points), seconds_since(t0), r.device_seconds,
                device_name.c_str());
  return buf;
}

int gen(int argc, char** argv) {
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
  if (answered_help_or_devices(args, help().c_str())) return 0;
  const GenRequest q = parse_request(args);
  Points points;
  const std::string summary = q.method != "sbn" ? generate_peer(q, points) : generate_sbn(args, q, points);
  if (q.out == "-") {
    for (const auto& x : points) std::printf("%.9g %.9g %.9g\n", float(x.x), float(x.y), float(x.z));
    std::fprintf(stderr, "%s\n", summary.c_str());
  } else {
    write_point_file(q.out, points);
    std::printf("%s\n", summary.c_str());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return sbn::run_tool("sbn-gen", gen, argc, argv); }
