// sbn-progressive-methods: builds a progressive table with the given options and prints the
// ratio of every prefix's eq. 4 energy to the conjectured optimum and (with --standalone DIR)
// to the standalone table of the same size. The measurements behind docs/progressive.md.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "cli/args.h"
#include "metrics/energy.h"
#include "metrics/prefix_energy.h"
#include "sets/point_file.h"
#include "simulation/progressive_build.h"
#include "util/atomic_file.h"
#include "util/conjectured_optimum.h"

namespace {

const char* kHelp =
    "usage: sbn-progressive-methods [--n N | --input FILE [--order]] [options]\n"
    "\n"
    "Builds a progressive table (or descends / orders the points of FILE) and prints one CSV row:\n"
    "label,N,seconds,worst_ratio,worst_k,median_ratio,worst_pow2_to_standalone,pow2_k,full_to_standalone\n"
    "(ratios of each prefix's eq. 4 energy to 0.8936 k^-3/4, from k = 16; per power of two on stderr).\n"
    "\n"
    "  --n N               size to build (default 1024)       --seed S         (default 1)\n"
    "  --power-of-two B    power-of-two share (default 0)     --full-set F     full-set share (default 0)\n"
    "  --every W           weight of every prefix (default 1) --min-prefix K   (default 16)\n"
    "  --iterations K      L-BFGS limit per descent (3000)    --stall REL      (default 1e-9)\n"
    "  --reorder R         elimination reorders per level     --final P        final reorders of every level\n"
    "  --growth G          level growth (default 2)           --movable L      only the last L levels move\n"
    "  --candidates C      insertion candidates (default 8)   --only K,K,...   with --input: weight only these k\n"
    "  --insertion I       gap (default) or greedy            --pool P         greedy pool (default 65536)\n"
    "  --block B           aligned-block share (default 0)   --emphasis R,P   R multiplicative-weight rounds, power P\n"
    "  --targets P,B,W,F   their targets (x1000): prefix, block, power of two and full set to standalone\n"
    "  --limit-scale S     exponent scale of the power-of-two and full-set targets (default 4)\n"
    "  --full-limit L      x1000: the full set's ratio to standalone the build presses to (default 1005.5)\n"
    "  --greedy-sequence   no levels and no descent: the greedy chord-sum sequence of N points\n"
    "                      from a pool of --pool points (the s = -1 greedy energy sequence)\n"
    "  --input FILE        start from these points ('x y z'); --iterations 1 only measures; --order orders\n"
    "                      them by elimination first\n"
    "  --standalone FILE   'n energy' lines: the standalone energies the ratios refer to\n"
    "  --csv OUT           every prefix's energy and ratio   --out OUT        the points\n"
    "  --label L           first CSV field\n"
    "  --swaps S           per level after the rounds: S swap trials per new point (order kept where\n"
    "                      no swap lowers the objective), then one more descent\n";

// Every option but the input: the build's settings.
sbn::ProgressiveOptions parse_options(const sbn::Args& args) {
  sbn::ProgressiveOptions o;
  o.seed = uint64_t(args.integer("seed", 1, 0, 1 << 30));
  o.candidates = uint32_t(args.integer("candidates", 8, 1, 1000));
  o.weights.min_prefix = uint32_t(args.integer("min-prefix", 16, 1, 65536));
  o.reorder_passes = uint32_t(args.integer("reorder", 0, 0, 100));
  o.final_passes = uint32_t(args.integer("final", 0, 0, 100));
  o.movable_levels = uint32_t(args.integer("movable", 0, 0, 100));
  o.growth = args.number("growth", 2, 1.0001, 100);
  o.weights.every_prefix = args.number("every", 1, 0, 1e9);
  o.weights.power_of_two = args.number("power-of-two", 0, 0, 1e9);
  o.weights.full_set = args.number("full-set", 0, 0, 1e9);
  o.weights.block = args.number("block", 0, 0, 1e9);
  if (args.has("emphasis")) {
    std::vector<uint32_t> e = args.integer_list("emphasis", "", 0, 1000);
    if (e.size() != 2) throw sbn::UsageError("--emphasis: ROUNDS,POWER");
    o.emphasis_rounds = e[0], o.emphasis_power = e[1];
  }
  o.targets.full_limit = args.number("full-limit", o.targets.full_limit * 1000, 1000, 100000) / 1000;
  o.targets.limit_power_scale = args.number("limit-scale", o.targets.limit_power_scale, 0, 1000);
  if (args.has("targets")) {
    std::vector<uint32_t> t = args.integer_list("targets", "", 1000, 100000);
    if (t.size() != 4) throw sbn::UsageError("--targets: PREFIX,BLOCK,POWER,FULL in thousandths");
    o.targets.prefix = t[0] / 1000.0, o.targets.block = t[1] / 1000.0;
    o.targets.power = t[2] / 1000.0, o.targets.full = t[3] / 1000.0;
  }
  o.pool = uint32_t(args.integer("pool", 65536, 1, 1 << 24));
  o.swap_trials = uint32_t(args.integer("swaps", 0, 0, 100000));
  const std::string insertion = args.get("insertion", "gap");
  if (insertion != "gap" && insertion != "greedy") throw sbn::UsageError("--insertion: gap or greedy");
  o.insertion = insertion == "greedy" ? sbn::Insertion::GreedySum : sbn::Insertion::LargestGap;
  o.descent.max_iterations = uint32_t(args.integer("iterations", 3000, 1, 1000000));
  o.descent.objective_stall = args.number("stall", 1e-9, 0, 1);
  o.log = [](const std::string& s) { std::fprintf(stderr, "%s\n", s.c_str()); };
  return o;
}

std::map<uint32_t, double> read_standalone(const sbn::Args& args) {
  std::map<uint32_t, double> standalone;
  if (args.has("standalone")) {
    std::ifstream in(args.get("standalone", ""));
    if (!in) throw sbn::UsageError("--standalone: cannot read " + args.get("standalone", ""));
    uint32_t k;
    double ek;
    while (in >> k >> ek) standalone[k] = ek;
  }
  return standalone;
}

// The ordered points: the greedy sequence, FILE descended (or as given), or a build.
sbn::Points make_points(const sbn::Args& args, const sbn::ProgressiveOptions& o, uint32_t n, double& seconds) {
  sbn::Points pts;
  if (args.has("greedy-sequence")) {
    auto t0 = std::chrono::steady_clock::now();
    sbn::insert_greedy(pts, n, o.pool, o.seed);
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  } else if (args.has("input")) {
    pts = sbn::read_point_file(args.get("input", ""));
    if (args.has("order")) pts = sbn::order_by_elimination(pts);
    if (o.descent.max_iterations > 1) {  // 1: measure the points as given
      sbn::SubsetWeights w = sbn::subset_weights(pts.size(), o.weights);
      if (args.has("only")) {
        std::fill(w.prefix.begin(), w.prefix.end(), 0.0);
        for (uint32_t k : args.integer_list("only", "", 1, uint32_t(pts.size()))) w.prefix[k - 1] = 1.0;
      }
      sbn::ProgressiveResult r = sbn::descend_progressive(pts, w, o.descent);
      std::fprintf(stderr, "descent: %.6f -> %.6f, %u iterations (%s)\n", r.objective_before, r.objective_after,
                   r.iterations, r.stop.c_str());
      pts = r.points;
      seconds = r.seconds;
    }
  } else {
    sbn::ProgressiveBuild b = sbn::build_progressive(n, o);
    pts = b.points;
    seconds = b.seconds;
  }
  return pts;
}

// The per-prefix CSV (returned), the power-of-two, band and block lines (stderr) and the one
// summary row (stdout).
std::string report(const sbn::Args& args, const sbn::Points& pts, const std::map<uint32_t, double>& standalone,
                   double seconds) {
  const uint32_t n = uint32_t(pts.size());
  std::vector<double> e = sbn::prefix_energies(pts);
  const sbn::PrefixRatios ratios = sbn::prefix_ratios(e, 16);
  std::string csv = "k,energy,ratio_to_conjectured\n";
  for (uint32_t k = 16; k <= n; ++k) {
    char line[96];
    std::snprintf(line, sizeof line, "%u,%.12e,%.6f\n", k, e[k - 1], ratios.ratio[k - 16]);
    csv += line;
  }
  double worst_pow2 = 0;
  uint32_t worst_pow2_k = 0;
  for (uint32_t k = 16; k <= n; k *= 2) {
    double rs = standalone.count(k) ? e[k - 1] / standalone.at(k) : 0;
    if (k < n && rs > worst_pow2) worst_pow2 = rs, worst_pow2_k = k;
    std::fprintf(stderr, "  k=%u ratio=%.5f to_standalone=%.5f\n", k, ratios.ratio[k - 16], rs);
  }
  double full_rs = standalone.count(n) ? e[n - 1] / standalone.at(n) : 0;
  for (const auto& b : sbn::prefix_bands(e))
    std::fprintf(stderr, "  band [%u,%u]: median %.4f worst %.4f (k=%u)\n", b.from, b.to, b.median, b.worst,
                 b.worst_at);
  for (const auto& b : sbn::block_summaries(pts))
    std::fprintf(stderr, "  blocks K=%u x%u: median %.4f worst %.4f (t=%u)\n", b.from, b.count, b.median, b.worst,
                 b.worst_at);
  // One CSV row: label,N,seconds,worst_ratio,worst_k,median_ratio,worst_pow2_to_standalone,its k,full_to_standalone
  std::printf("%s,%u,%.1f,%.5f,%u,%.5f,%.5f,%u,%.5f\n", args.get("label", "-").c_str(), n, seconds, ratios.worst,
              ratios.worst_k, ratios.median, worst_pow2, worst_pow2_k, full_rs);
  return csv;
}

int run(int argc, char** argv) {
  sbn::Args args(argc, argv,
                 {"n",          "seed",     "candidates", "min-prefix",  "every",      "power-of-two", "full-set",
                  "iterations", "stall",    "out",        "csv",         "input",      "only",         "growth",
                  "reorder",    "final",    "movable",    "standalone",  "label",      "insertion",    "pool",
                  "block",      "emphasis", "targets",    "limit-scale", "full-limit", "swaps"},
                 {"order", "help", "greedy-sequence"});
  if (args.has("help")) {
    std::fputs(kHelp, stdout);
    return 0;
  }
  const uint32_t n = uint32_t(args.integer("n", 1024, 16, 65536));
  sbn::ProgressiveOptions o = parse_options(args);
  // Standalone energies ("n energy" lines): the best single set of each size we have.
  const std::map<uint32_t, double> standalone = read_standalone(args);
  for (const auto& [k, ek] : standalone) o.targets.standalone[k] = ek / sbn::conjectured_optimum(k);
  double seconds = 0;
  const sbn::Points pts = make_points(args, o, n, seconds);
  if (pts.size() < 16) throw sbn::UsageError("the report starts at k = 16: give at least 16 points");
  const std::string csv = report(args, pts, standalone, seconds);
  if (args.has("csv")) sbn::write_file_atomically(args.get("csv", ""), csv);
  if (args.has("out")) sbn::write_point_file(args.get("out", ""), pts);
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return sbn::run_cli("sbn-progressive-methods", run, argc, argv); }
