#include "bake_settings_json.h"

#include <algorithm>

#include "basin_hops.h"

namespace sbn {

nlohmann::json plain_settings_json(const TuneSettings& settings, uint32_t n, const std::string& device,
                                   const std::string& tool_version, const std::vector<PublicStart>& starts) {
  nlohmann::json j = {{"law", law_name(settings.law)},
                      {"max_iterations", settings.max_iterations},
                      {"tolerance", settings.tolerance},
                      {"check_every", settings.check_every},
                      {"plateau", settings.plateau},
                      {"candidates_first_start", settings.steps_per_start},
                      {"seed", settings.seed},
                      {"descent",
                       {{"method", "lbfgs-double"},
                        {"max_iterations", settings.descent.max_iterations},
                        {"energy_stall", settings.descent.energy_stall},
                        {"memory", settings.descent.memory}}},
                      {"device", device},
                      {"tool_version", tool_version}};
  // Above fast_above the descent runs on the near-linear sum: its settings are part of those
  // sizes' settings (the smaller sizes keep the settings they were baked with).
  // Added only where they apply, so tables baked before either existed keep their settings.
  const DescentSettings& converged = settings.converged_descent;
  const nlohmann::json converged_json = {{"method", "lbfgs-double"},
                                         {"max_iterations", converged.max_iterations},
                                         {"energy_stall", converged.energy_stall},
                                         {"memory", converged.memory}};
  for (const PublicStart& start : starts)
    j[start.settings_key] = {{"name", start.name},
                             {"file", start.file},
                             {"sha256", start.sha256},
                             {"order", "seeded shuffle"},
                             {"descent", n > settings.fast_above ? nlohmann::json("fast_descent") : converged_json}};
  if (hops_at(settings, n) > 0) {
    j["basin_hops"] = {{"steps", hops_at(settings, n)},
                       {"sigma_spacings", settings.hop_sigma},
                       {"seed_offset", settings.hop_seed_offset},
                       {"descent", converged_json}};
    if (hop_chains(n) > 1) j["basin_hops"]["chains"] = hop_chains(n);
  }
  if (n > settings.fast_above)
    j["fast_descent"] = {{"above", settings.fast_above},
                         {"nodes", settings.fast_sum.nodes},
                         {"theta", settings.fast_sum.theta},
                         {"leaf_size", settings.fast_sum.leaf_size},
                         {"rebuild_spacings", settings.fast_rebuild_spacings},
                         {"max_iterations", std::min(settings.descent.max_iterations, settings.fast_iterations)},
                         {"start", "refined table of N/4, seeded shuffle"}};
  return j;
}

nlohmann::json progressive_settings_json(const ProgressiveOptions& options, const std::string& tool_version) {
  const PrefixWeights& pw = options.weights;
  return {{"method", "progressive"},
          {"first_level", options.first_level},
          {"growth", options.growth},
          {"insertion", options.insertion == Insertion::GreedySum ? "greedy-chord-sum" : "largest-gap"},
          {"pool", options.pool},
          {"candidates", options.candidates},
          {"reorder_passes", options.reorder_passes},
          {"weights",
           {{"min_prefix", pw.min_prefix},
            {"every_prefix", pw.every_prefix},
            {"power_of_two", pw.power_of_two},
            {"full_set", pw.full_set},
            {"block", pw.block}}},
          {"emphasis",
           {{"rounds", options.emphasis_rounds},
            {"power", options.emphasis_power},
            {"targets",
             {{"prefix", options.targets.prefix},
              {"block", options.targets.block},
              {"power_of_two_to_standalone", options.targets.power},
              {"full_to_standalone", options.targets.full},
              {"limit_power_scale", options.targets.limit_power_scale},
              {"full_limit_to_standalone", options.targets.full_limit}}}}},
          {"seed", options.seed},
          {"descent",
           {{"method", "lbfgs-double"},
            {"max_iterations", options.descent.max_iterations},
            {"objective_stall", options.descent.objective_stall},
            {"memory", options.descent.memory}}},
          {"tool_version", tool_version}};
}

}  // namespace sbn
