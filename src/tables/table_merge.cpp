#include "tables/table_merge.h"

#include <filesystem>
#include <map>

#include "tables/table_bin.h"

namespace sbn {

namespace {

// The bake settings a table was made with ("settings" of its tuning record), or null.
// What must agree between shards: the settings less their parts that depend on the size by
// design (a size's start files, its number of hops, the fast sum above 4096).
nlohmann::json settings_of(const TableSetEntry& e) {
  nlohmann::json s = e.tuning.value("settings", nlohmann::json());
  if (!s.is_object()) return s;
  s.erase("published_start");
  s.erase("searched_start");
  s.erase("fast_descent");
  if (s.contains("basin_hops") && s["basin_hops"].is_object()) {
    s["basin_hops"].erase("steps");
    s["basin_hops"].erase("chains");
  }
  return s;
}

// The settings of a plain and of a progressive bake differ by design: compare each class apart.
const char* table_class(const TableSetEntry& e) { return e.table.progressive ? "progressive" : "plain"; }

}  // namespace

ManifestTableSet plan_merge(const std::vector<std::string>& shards, const MergeOptions& options) {
  if (shards.empty()) throw MergeRefused("no shard to merge");
  ManifestTableSet merged;
  std::map<std::string, std::pair<std::string, nlohmann::json>> settings;  // class -> (shard, settings)
  std::map<std::string, std::pair<std::string, TableSetEntry>> by_name;    // name -> (shard, entry)
  for (const std::string& shard : shards) {
    const std::string manifest = (std::filesystem::path(shard) / kManifestName).string();
    if (!std::filesystem::is_regular_file(manifest)) throw MergeRefused(shard + ": no " + kManifestName);
    std::vector<std::string> problems = verify_manifest(manifest);
    if (!problems.empty())
      throw MergeRefused(shard + ": does not verify: " + problems[0] +
                         (problems.size() > 1 ? " (+" + std::to_string(problems.size() - 1) + " more)" : ""));
    ManifestTableSet set;
    try {
      set = table_set_from_bins(shard);
    } catch (const std::runtime_error& e) {
      throw MergeRefused(shard + ": " + e.what());
    }
    if (merged.options.tool_version.empty()) {
      merged.options = set.options;
    } else if (!options.allow_mismatch) {
      if (set.options.tool_version != merged.options.tool_version)
        throw MergeRefused(shard + ": baked by " + set.options.tool_version + ", " + shards[0] + " by " +
                           merged.options.tool_version + " (--allow-mismatch merges them anyway)");
      if (set.options.kind != merged.options.kind)
        throw MergeRefused(shard + ": holds " + set.options.kind + " tables, " + shards[0] + " " + merged.options.kind +
                           " (--allow-mismatch merges them anyway)");
    }
    for (TableSetEntry& e : set.tables) {
      const std::string name = table_name(e.table);
      auto [it, fresh] = settings.try_emplace(table_class(e), shard, settings_of(e));
      if (!fresh && it->second.second != settings_of(e) && !options.allow_mismatch)
        throw MergeRefused(shard + ": " + name + " was baked with other settings than the " + table_class(e) +
                           " tables of " + it->second.first + " (--allow-mismatch merges them anyway)");
      auto seen = by_name.find(name);
      if (seen != by_name.end()) {
        const TableSetEntry& a = seen->second.second;
        bool same = encode_table_bin(a.table) == encode_table_bin(e.table) && a.table.energy == e.table.energy &&
                    a.table.law == e.table.law && a.tuning == e.tuning && a.command == e.command && a.kind == e.kind;
        if (!same)
          throw MergeRefused("conflicting shards: " + name + " differs between " + seen->second.first + " and " +
                             shard);
        continue;  // the same table twice: keep one
      }
      by_name.emplace(name, std::make_pair(shard, e));
      merged.tables.push_back(std::move(e));
    }
  }
  if (!options.command.empty()) merged.options.command = options.command;
  return merged;
}

size_t merge_table_sets(const std::vector<std::string>& shards, const std::string& out, const MergeOptions& options) {
  ManifestTableSet merged = plan_merge(shards, options);
  write_table_set(out, merged.tables, merged.options);
  return merged.tables.size();
}

}  // namespace sbn
