#include "progressive_bake.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "metrics/energy.h"
#include "metrics/prefix_energy.h"
#include "metrics/structure.h"
#include "util/conjectured_optimum.h"

namespace sbn {

ProgressiveOptions default_progressive_options() {
  // docs/progressive.md, "The trade-off front": greedy insertion, every prefix weighted, light
  // power-of-two and full-set weights, aligned blocks, then multiplicative-weight rounds toward
  // the targets. The point on the front where every prefix band, every block size, every power
  // of two and the full set are at or below the greedy sequence's and Owen-scrambled Sobol's;
  // the full set pays for it (4.9% above the standalone table at N = 4096).
  ProgressiveOptions o;
  o.first_level = 16;
  o.insertion = Insertion::GreedySum;
  o.pool = 65536;
  o.reorder_passes = 0;
  o.weights.min_prefix = 16;
  o.weights.every_prefix = 1;
  o.weights.power_of_two = 0.25;
  o.weights.full_set = 1;
  o.weights.block = 0.35;
  o.emphasis_rounds = 5;
  o.emphasis_power = 16;
  o.targets.prefix = 1.10;
  o.targets.block = 1.20;
  o.targets.power = 1.10;
  o.targets.full = 1.01;
  o.targets.limit_power_scale = 1;
  // A guard, not a target: a build whose full set ends this far above the standalone table
  // gets its full set pressed (the committed build ends well inside it).
  o.targets.full_limit = 1.10;
  o.descent.max_iterations = 300;  // per descent
  return o;
}

namespace {

nlohmann::json bands_json(const std::vector<double>& energies) {
  nlohmann::json bands = nlohmann::json::array();
  for (const RatioSummary& b : prefix_bands(energies))
    bands.push_back({{"from_k", b.from},
                     {"to_k", b.to},
                     {"median_ratio_to_optimum", b.median},
                     {"worst_ratio_to_optimum", b.worst},
                     {"worst_k", b.worst_at}});
  return bands;
}

}  // namespace

nlohmann::json greedy_baseline(uint32_t n, uint32_t pool, uint64_t seed) {
  Points g;
  insert_greedy(g, n, pool, seed);
  const std::vector<double> e = prefix_energies(g);
  const PrefixRatios r = prefix_ratios(e, std::min<uint32_t>(16, n));
  return {{"pool", pool},
          {"seed", seed},
          {"median_ratio_to_optimum", r.median},
          {"worst_ratio_to_optimum", r.worst},
          {"bands", bands_json(e)}};
}

nlohmann::json prefix_report(const Points& points, const std::map<uint32_t, double>& standalone) {
  const uint32_t n = uint32_t(points.size());
  std::vector<double> e = prefix_energies(points);
  const uint32_t from = std::min<uint32_t>(16, n);
  const PrefixRatios ratios = prefix_ratios(e, from);
  nlohmann::json checkpoints = nlohmann::json::array();
  // Checkpoints: every power of two, and half-way between two (3 x 2^m: the middle of a
  // level, where the prefix holds half of the level's new points), and N.
  std::vector<uint32_t> ks;
  for (uint32_t k = from; k < n; k *= 2) {
    ks.push_back(k);
    if (k + k / 2 < n && k >= 16) ks.push_back(k + k / 2);
  }
  ks.push_back(n);
  bool all_free = true;
  for (uint32_t k : ks) {
    Points prefix(points.begin(), points.begin() + k);
    StructureReport st = measure_structure(prefix);
    all_free = all_free && !st.structured;
    nlohmann::json c = {{"k", k},
                        {"energy", e[k - 1]},
                        {"ratio_to_optimum", ratios.ratio[k - from]},
                        {"spectral_roughness", st.roughness},
                        {"roughness_judged", st.roughness_judged},
                        {"verdict", st.verdict}};
    if (auto it = standalone.find(k); it != standalone.end()) c["ratio_to_standalone"] = e[k - 1] / it->second;
    checkpoints.push_back(c);
  }
  nlohmann::json blocks = nlohmann::json::array();
  // Aligned blocks [tK, (t+1)K): what frame t of a renderer taking K directions a frame sees.
  for (const RatioSummary& b : block_summaries(points))
    blocks.push_back({{"size", b.from},
                      {"count", b.count},
                      {"median_ratio_to_optimum", b.median},
                      {"worst_ratio_to_optimum", b.worst},
                      {"worst_t", b.worst_at}});
  return {{"from_k", from},
          {"bands", bands_json(e)},
          {"blocks", blocks},
          {"worst_ratio_to_optimum", ratios.worst},
          {"worst_k", ratios.worst_k},
          {"median_ratio_to_optimum", ratios.median},
          {"checkpoints_structure_free", all_free},
          {"checkpoints", checkpoints}};
}

namespace {

// The options with the power-of-two and full-set targets made relative to the standalone
// tables of those sizes.
ProgressiveOptions aimed_at(const ProgressiveOptions& options, const std::map<uint32_t, double>& standalone) {
  ProgressiveOptions o = options;
  for (const auto& [k, e] : standalone) o.targets.standalone[k] = e / conjectured_optimum(k);
  return o;
}

nlohmann::json ratios_targeted(uint32_t n, const ProgressiveOptions& o) {
  nlohmann::json used = nlohmann::json::object();
  for (uint32_t k = 16; k <= n; k *= 2) used[std::to_string(k)] = o.targets.standalone_ratio(k);
  return used;
}

}  // namespace

nlohmann::json standalone_ratios_targeted(uint32_t n, const ProgressiveOptions& options,
                                          const std::map<uint32_t, double>& standalone) {
  return ratios_targeted(n, aimed_at(options, standalone));
}

ProgressiveBake bake_progressive(uint32_t n, const ProgressiveOptions& options,
                                 const std::map<uint32_t, double>& standalone) {
  auto t0 = std::chrono::steady_clock::now();
  // The standalone tables are the plain tables in the output directory; the targets they give
  // are recorded in the tuning below.
  const ProgressiveOptions o = aimed_at(options, standalone);
  const nlohmann::json used = ratios_targeted(n, o);
  ProgressiveBuild b = build_progressive(n, o);
  ProgressiveBake out;
  for (const auto& p : b.points) out.points.push_back(glm::dvec3(glm::vec3(p)));  // as stored
  out.energy = energy(out.points);
  nlohmann::json levels = nlohmann::json::array();
  auto ms = [](double sec) { return std::round(sec * 1000) / 1000; };
  for (const auto& l : b.levels)
    levels.push_back({{"size", l.size},
                      {"iterations", l.iterations},
                      {"evaluations", l.evaluations},
                      {"stop", l.stop},
                      {"objective_before", l.objective_before},
                      {"objective_after", l.objective_after},
                      {"seconds", ms(l.seconds)}});
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  nlohmann::json greedy = greedy_baseline(n, o.pool, o.seed);
  out.greedy_median_ratio = greedy["median_ratio_to_optimum"].get<double>();
  out.tuning = {{"method", "greedy insertion + prefix- and block-weighted eq. 4 descent, multiplicative-weight rounds"},
                {"levels", levels},
                {"standalone_ratios_targeted", used},
                {"prefixes", prefix_report(out.points, standalone)},
                {"greedy_sequence", greedy},
                {"seconds", ms(out.seconds)}};
  out.median_ratio = out.tuning["prefixes"]["median_ratio_to_optimum"].get<double>();  // computed once, in the report
  return out;
}

}  // namespace sbn
