// sbn-eval: every quality metric of one or more point files, as text or JSON.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "cli/args.h"
#include "metrics/pair_correlation.h"
#include "metrics/quality.h"
#include "metrics/spectrum.h"
#include "metrics/structure.h"
#include "sets/point_file.h"

namespace {

const char* kUsage = R"(usage: sbn-eval [options] FILE...
Quality metrics of point sets on the unit sphere (files of "x y z" lines).

  --json            one JSON array, an object per file, instead of text
  --spectrum L      also the angular power spectrum P(l), l = 0..L (O(N^2 L))
  --start FILE      the set's start (same N, same order): also measure how much of its
                    neighbour pattern survived (structure, docs/structure.md)
  --pcf BINS        also the pair-correlation function, BINS angle bins
  --pcf-max ANGLE   its range in radians (default min(pi, 8 sqrt(4 pi / N)))
  --caps M          cap centres for the cap discrepancy (default 1024)
  --rotations K     random rotations for the integration errors (default 32)
  --seed S          seed of those rotations (default 1)
  --help            this text

Metrics: energy (paper eq. 4) and its ratio to 0.8936 N^-3/4; separation (min geodesic
distance, rad) and times sqrt(N); covering radius (exact, from the spherical Voronoi
cells) and times sqrt(N); mesh ratio = covering / (separation / 2); cap discrepancy
(sup over M centres, all heights: a lower bound); structure: spectral roughness around
the blue-noise ring (> 0.55 flags global order, judged from N = 512), the share of points in
antipodal pairs, and with --start the share of 6-nearest-neighbour pairs kept from the start
(> 0.8 flags it; docs/structure.md); integration errors (mean, rms, max
|error| over K rotations) of a polynomial, tanh steps, cap indicators, and Y_l0 for
l = 1, 2, 4, 8 (see src/metrics/integration.h for the integrands and their integrals).
Bad input: one line "sbn-eval: ..." on stderr, exit code 2.
)";

struct Extras {
  uint32_t spectrum_l = 0, pcf_bins = 0;
  bool spectrum = false, pcf = false;
  double pcf_max = -1;  // < 0: the default range for the file's N
  sbn::Points start;    // empty: no --start
};

double pcf_range(const Extras& x, size_t n) {
  return x.pcf_max > 0 ? x.pcf_max : std::min(std::numbers::pi, 8.0 * std::sqrt(4.0 * std::numbers::pi / double(n)));
}

nlohmann::json to_json(const std::string& path, const sbn::Points& pts, const sbn::QualityReport& r,
                       const sbn::QualityOptions& o, const Extras& x) {
  nlohmann::json j;
  j["file"] = path;
  j["n"] = r.n;
  j["energy"] = r.energy;
  j["energy_ratio"] = r.energy_ratio;
  j["separation"] = r.separation.angle;
  j["separation_scaled"] = r.separation_scaled;
  j["covering_radius"] = r.covering.radius;
  j["covering_scaled"] = r.covering_scaled;
  j["covering_exact"] = r.covering.exact;
  j["mesh_ratio"] = r.mesh_ratio;
  j["cap_discrepancy"] = r.cap.sup;
  j["cap_centres"] = o.cap_centres;
  j["rotations"] = o.rotations;
  j["seed"] = o.seed;
  for (const auto& e : r.integration)
    j["integration"][e.name] = {{"exact", e.exact}, {"mean_abs", e.mean_abs}, {"rms", e.rms}, {"max_abs", e.max_abs}};
  auto st = sbn::measure_structure(pts, x.start);
  j["structure"] = {{"spectral_roughness", st.roughness},
                    {"roughness_judged", st.roughness_judged},
                    {"antipodal_fraction", st.antipodal},
                    {"structured", st.structured},
                    {"verdict", st.verdict}};
  if (st.memory >= 0) j["structure"]["neighbour_memory"] = st.memory;
  if (x.spectrum) j["spectrum"] = sbn::angular_power_spectrum(pts, x.spectrum_l);
  if (x.pcf) {
    auto p = sbn::pair_correlation(pts, x.pcf_bins, pcf_range(x, pts.size()));
    j["pcf"] = {{"edges", p.edges}, {"pairs", p.pairs}, {"g", p.g}};
  }
  return j;
}

void print_text(const std::string& path, const sbn::Points& pts, const sbn::QualityReport& r,
                const sbn::QualityOptions& o, const Extras& x) {
  std::printf("%s\n", path.c_str());
  std::printf("  points            %zu\n", r.n);
  std::printf("  energy            %.6e   (x %.5f of 0.8936 N^-3/4)\n", r.energy, r.energy_ratio);
  std::printf("  separation        %.6e rad (x sqrt(N): %.5f)\n", r.separation.angle, r.separation_scaled);
  std::printf("  covering radius   %.6e rad (x sqrt(N): %.5f)%s\n", r.covering.radius, r.covering_scaled,
              r.covering.exact ? "" : "  [probe estimate, lower bound]");
  std::printf("  mesh ratio        %.5f\n", r.mesh_ratio);
  std::printf("  cap discrepancy   %.6e   (%u centres, all heights)\n", r.cap.sup, o.cap_centres);
  std::printf("  integration error over %u rotations (seed %llu):\n", o.rotations, (unsigned long long)o.seed);
  std::printf("    %-12s %14s %12s %12s %12s\n", "integrand", "exact", "mean|err|", "rms", "max|err|");
  for (const auto& e : r.integration)
    std::printf("    %-12s %14.10f %12.4e %12.4e %12.4e\n", e.name.c_str(), e.exact, e.mean_abs, e.rms, e.max_abs);
  auto st = sbn::measure_structure(pts, x.start);
  std::printf("  structure         %s (spectral roughness %.3f%s, antipodal pairs %.3f", st.verdict.c_str(),
              st.roughness, st.roughness_judged ? "" : " not judged below N = 512", st.antipodal);
  if (st.memory >= 0) std::printf(", neighbour memory %.3f", st.memory);
  std::printf(")\n");
  if (x.spectrum) {
    std::printf("  spectrum P(l):\n");
    auto s = sbn::angular_power_spectrum(pts, x.spectrum_l);
    for (size_t l = 0; l < s.size(); ++l) std::printf("    %4zu %.6e\n", l, s[l]);
  }
  if (x.pcf) {
    auto p = sbn::pair_correlation(pts, x.pcf_bins, pcf_range(x, pts.size()));
    std::printf("  pair correlation (angle from, to [rad], pairs, g):\n");
    for (size_t k = 0; k < p.g.size(); ++k)
      std::printf("    %.6e %.6e %10llu %.5f\n", p.edges[k], p.edges[k + 1], (unsigned long long)p.pairs[k], p.g[k]);
  }
}

int run(int argc, char** argv) {
  sbn::Args args(argc, argv, {"spectrum", "pcf", "pcf-max", "caps", "rotations", "seed", "start"}, {"json", "help"});
  if (args.has("help")) {
    std::fputs(kUsage, stdout);
    return 0;
  }
  if (args.positional().empty()) throw sbn::UsageError("no point files given (see --help)");
  sbn::QualityOptions o;
  o.cap_centres = uint32_t(args.integer("caps", o.cap_centres, 1, 1u << 20));
  o.rotations = uint32_t(args.integer("rotations", o.rotations, 1, 1u << 20));
  o.seed = args.integer("seed", o.seed, 0, UINT64_MAX);
  Extras x;
  x.spectrum = args.has("spectrum");
  x.spectrum_l = uint32_t(args.integer("spectrum", 0, 0, 100000));
  x.pcf = args.has("pcf");
  x.pcf_bins = uint32_t(args.integer("pcf", 1, 1, 1000000));
  x.pcf_max = args.number("pcf-max", -1, 1e-9, std::numbers::pi + 1e-9);
  // Read everything first: a bad file stops the run before any output.
  std::vector<sbn::Points> sets;
  for (const auto& path : args.positional()) {
    sets.push_back(sbn::read_point_file(path));
    if (sets.back().size() < 2)  // energy, separation and the rest need a pair
      throw sbn::UsageError(path + ": holds 1 point; the metrics need at least 2");
  }
  if (args.has("start")) {
    x.start = sbn::read_point_file(args.get("start", ""));
    for (size_t k = 0; k < sets.size(); ++k)
      if (sets[k].size() != x.start.size())
        throw sbn::UsageError("--start has " + std::to_string(x.start.size()) + " points but " + args.positional()[k] +
                              " has " + std::to_string(sets[k].size()));
  }
  nlohmann::json all = nlohmann::json::array();
  for (size_t k = 0; k < sets.size(); ++k) {
    const auto& path = args.positional()[k];
    auto report = sbn::evaluate_quality(sets[k], o);
    if (args.has("json"))
      all.push_back(to_json(path, sets[k], report, o, x));
    else
      print_text(path, sets[k], report, o, x);
  }
  if (args.has("json")) std::cout << all.dump(2) << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return sbn::run_cli("sbn-eval", run, argc, argv); }
