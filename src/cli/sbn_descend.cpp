// sbn-descend: runs the double-precision descent of eq. 4 (the bake's last stage) on a point
// file, and reports how far the energy fell: the check that a table sits at a local minimum.
#include <cstdio>
#include <string>

#include "cli/args.h"
#include "sets/point_file.h"
#include "simulation/energy_descent.h"
#include "simulation/fast_energy_descent.h"
#include "util/atomic_file.h"

namespace {

const char* kHelp =
    "usage: sbn-descend FILE [--iterations K] [--check REL] [--out OUT]\n"
    "\n"
    "Descends eq. 4 (E_N = sqrt(4/3 - sum |x_i - x_j| / N^2)) from the points in FILE (\"x y z\"\n"
    "lines; for a baked table: sbn-table dump tables/sbn_0256.bin > p.txt) with double-precision\n"
    "L-BFGS and prints N, the energy before and after, the relative drop, iterations and the\n"
    "final rms tangential gradient.\n"
    "\n"
    "  --iterations K  L-BFGS iteration limit (default 400)\n"
    "  --stall REL     stop once 10 iterations lowered the energy by less than REL, relative\n"
    "                  (default 1e-10; 0 runs all K unless the line search gives out)\n"
    "  --check REL     exit code 1 if the energy fell by more than REL (relative): FILE was\n"
    "                  not at a local minimum of eq. 4 to that tolerance\n"
    "  --out OUT       write the descended points (9 significant digits)\n"
    "  --trace CSV     write 'iteration,energy,seconds' after every iteration\n"
    "  --log-every K   print 'iteration energy seconds' to stderr every K iterations\n"
    "  --fast          descend on the near-linear pair sum (simulation/fast_chord_sum.h; the\n"
    "                  traced energies are its own, energy_after is exact)\n"
    "  --nodes Q       with --fast: Chebyshev nodes per cell axis (default 8)\n"
    "  --theta T       with --fast: far-pair opening parameter (default 0.9)\n"
    "  --leaf L        with --fast: leaf size (default 64)\n"
    "  --rebuild D     with --fast: rebuild after a move of D mean spacings (default 2)\n";

int run(int argc, char** argv) {
  sbn::Args args(argc, argv,
                 {"iterations", "stall", "check", "out", "trace", "nodes", "theta", "leaf", "rebuild", "log-every"},
                 {"help", "fast"});
  if (args.has("help")) {
    std::fputs(kHelp, stdout);
    return 0;
  }
  if (args.positional().size() != 1) throw sbn::UsageError("give exactly one point file (see --help)");
  sbn::DescentSettings s;
  s.max_iterations = uint32_t(args.integer("iterations", 400, 1, 1000000));
  s.energy_stall = args.number("stall", s.energy_stall, 0, 1);
  double check = args.number("check", -1, 0, 1);
  const uint32_t log_every = uint32_t(args.integer("log-every", 0, 0, 1000000));
  sbn::Points pts = sbn::read_point_file(args.positional()[0]);
  if (pts.size() < 2) throw sbn::UsageError(args.positional()[0] + ": needs at least 2 points");
  std::string trace;
  if (args.has("trace") || log_every) {
    trace = "iteration,energy,seconds\n";
    s.on_iteration = [&](uint32_t k, double e, double sec) {
      char line[96];
      std::snprintf(line, sizeof line, "%u,%.12e,%.4f\n", k, e, sec);
      trace += line;
      if (log_every && k % log_every == 0) std::fprintf(stderr, "%s", line);
    };
  }
  const bool fast = args.has("fast");
  if (!fast && (args.has("nodes") || args.has("theta") || args.has("leaf") || args.has("rebuild")))
    throw sbn::UsageError("--nodes, --theta, --leaf and --rebuild need --fast");
  sbn::DescentResult r;
  std::string extra;
  if (fast) {
    sbn::FastDescentSettings fs;
    fs.descent = s;
    fs.sum.nodes = uint32_t(args.integer("nodes", fs.sum.nodes, 2, 16));
    fs.sum.theta = args.number("theta", fs.sum.theta, 0.01, 0.99);
    fs.sum.leaf_size = uint32_t(args.integer("leaf", fs.sum.leaf_size, 1, 1u << 20));
    fs.rebuild_spacings = args.number("rebuild", fs.rebuild_spacings, 1e-3, 1e3);
    sbn::FastDescentResult fr = sbn::descend_energy_fast(pts, fs);
    char line[160];
    std::snprintf(line, sizeof line, " builds=%u approx_energy_after=%.12e exact_check_seconds=%.2f", fr.builds,
                  fr.approx_energy_after, fr.exact_check_seconds);
    extra = line;
    r = std::move(fr);
  } else {
    r = sbn::descend_energy(pts, s);
  }
  if (args.has("trace")) sbn::write_file_atomically(args.get("trace", ""), trace);
  if (args.has("out")) sbn::write_point_file(args.get("out", ""), r.points);
  double drop = (r.energy_before - r.energy_after) / r.energy_before;
  std::printf(
      "N=%zu energy_before=%.12e energy_after=%.12e relative_drop=%.3e iterations=%u evaluations=%u "
      "stop=%s gradient_rms=%.3e seconds=%.2f%s\n",
      pts.size(), r.energy_before, r.energy_after, drop, r.iterations, r.evaluations, r.stop.c_str(), r.gradient_rms,
      r.seconds, extra.c_str());
  if (check >= 0 && drop > check) {
    std::fprintf(stderr, "sbn-descend: %s is not at a local minimum: the energy fell by %.3e > %.3e\n",
                 args.positional()[0].c_str(), drop, check);
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return sbn::run_cli("sbn-descend", run, argc, argv); }
