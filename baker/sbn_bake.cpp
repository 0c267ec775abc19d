// sbn-bake: bakes one tuned spherical blue noise set per size into tables a renderer embeds.
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>

#include "cli/args.h"
#include "cli/device_options.h"
#include "large_figures.h"
#include "large_structure.h"
#include "metrics/energy.h"
#include "metrics/structure.h"
#include "progressive_bake.h"
#include "refined_start.h"
#include "sets/basic_sets.h"
#include "size_spec.h"
#include "tables/manifest.h"
#include "tables/sha256.h"
#include "tuner.h"
#include "util/conjectured_optimum.h"
#include "util/directory_lock.h"
#include "util/file_set_commit.h"

namespace {

// `word` as one POSIX shell word: as it is when it holds only characters the shell leaves
// alone, else in single quotes (a ' inside as '\''), so the regenerating command written into
// the headers runs as printed.
std::string shell_word(const std::string& word) {
  bool plain = !word.empty();
  for (char c : word) plain = plain && (std::isalnum(static_cast<unsigned char>(c)) || std::strchr("_./+-:@%,=", c));
  if (plain) return word;
  std::string q = "'";
  for (char c : word) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

const char* kVersion = "sbn-bake 0.1.0";

const char* kHelp =
    "usage: sbn-bake --sizes SPEC [--out DIR] [options]\n"
    "\n"
    "Bakes one spherical blue noise point set per size into DIR (default tables/). Each size:\n"
    "seeded random starts (structure-free), the paper's dynamics with qs tuned per size, then a\n"
    "double-precision descent of eq. 4 to a local minimum; the lowest energy is kept. Writes\n"
    "sbn_NNNN.h (C/C++ and GLSL), sbn_NNNN.bin, sbn_tables.h and\n"
    "manifest.json. Sizes whose files already match the manifest and these settings are\n"
    "kept unless --force. Each write replaces the whole set in one atomic step; a second\n"
    "bake into the same DIR waits for the first. A damaged table is reported, and re-baked\n"
    "if its size is in SPEC (else the bake stops: nothing is dropped).\n"
    "\n"
    "  --sizes SPEC         N, A..B (doubling: 32..4096), A..B:S (step S), comma lists;\n"
    "                       each size 2..65536; above 4096 no dynamics: the table of N/4\n"
    "                       (baked first if DIR lacks it) is refined to N points and descended\n"
    "                       on a near-linear pair sum, its order a seeded shuffle (docs/scaling.md)\n"
    "  --out DIR            output directory (default tables)\n"
    "  --law L              inverse-square (default), cosine, cosine-all, chord (eq. 4's gradient)\n"
    "  --iterations K       dynamics iteration limit per candidate (default 2000)\n"
    "  --candidates C       qs candidates on the first start (default 2)\n"
    "  --descent-iterations K  L-BFGS iteration limit of the eq. 4 descent (default 3000;\n"
    "                       with --progressive 300 per descent)\n"
    "  --seed S             seed of the first random start (default 1; more starts use S+1, ...)\n"
    "  --force              re-bake sizes that are already current\n"
    "  --progressive        bake progressive tables instead (sbn_progressive_NNNN): every prefix\n"
    "                       of the first K points, K = 1..N, is a good K-point set\n"
    "                       (docs/progressive.md); the plain tables in DIR are kept\n";

using Clock = std::chrono::steady_clock;

int bake(int argc, char** argv) {
  using namespace sbn;
  std::set<std::string> options = {"sizes", "out", "law", "iterations", "candidates", "seed", "descent-iterations"};
  std::set<std::string> flags = {"help", "force", "progressive"};
  add_device_options(options, flags);
  Args args(argc, argv, options, flags);
  if (answered_help_or_devices(args, kHelp)) return 0;
  if (!args.has("sizes")) throw UsageError("--sizes is required (e.g. --sizes 32..4096)");
  const bool progressive = args.has("progressive");
  std::vector<uint32_t> sizes;
  try {
    sizes = parse_size_spec(args.get("sizes", ""));
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--sizes: ") + e.what());
  }
  // Above fast_above a size starts from the table of a quarter its size: bake those first.
  std::vector<uint32_t> parents_added;
  if (!progressive) sizes = with_refinement_parents(sizes, TuneSettings{}.fast_above, parents_added);
  std::string out = args.get("out", "tables");
  // The name goes into every header's regenerating command: check it before any work.
  if (out.empty()) throw UsageError("--out: empty directory name");
  for (char c : out)
    if (c < 0x20 || c > 0x7e) throw UsageError("--out: the directory name must be printable ASCII");
  if (out.back() == '\\') throw UsageError("--out: the directory name must not end in '\\'");
  // The headers' comments are /* */: a "*/" in the name would end one.
  if (out.find("*/") != std::string::npos) throw UsageError("--out: the directory name must not contain '*/'");
  const std::string out_arg = shell_word(out);  // as the regenerating command writes it
  TuneSettings settings;
  settings.law = parse_law(args.get("law", "inverse-square"));
  settings.max_iterations = uint32_t(args.integer("iterations", settings.max_iterations, 1, 1000000));
  settings.steps_per_start = uint32_t(args.integer("candidates", settings.steps_per_start, 1, 64));
  settings.seed = args.integer("seed", settings.seed, 0, UINT64_MAX);
  settings.descent.max_iterations =
      uint32_t(args.integer("descent-iterations", settings.descent.max_iterations, 1, 1000000));
  bool force = args.has("force");
  if (progressive && (args.has("law") || args.has("iterations") || args.has("candidates")))
    throw UsageError("--progressive uses no dynamics: --law, --iterations and --candidates do not apply");
  ProgressiveOptions progressive_options = default_progressive_options();
  progressive_options.seed = settings.seed;
  if (args.has("descent-iterations")) progressive_options.descent.max_iterations = settings.descent.max_iterations;

  // The flags that change the result; they go into every regenerating command.
  std::string setting_flags;
  if (args.has("law")) setting_flags += " --law " + std::string(law_name(settings.law));
  if (args.has("iterations")) setting_flags += " --iterations " + std::to_string(settings.max_iterations);
  if (args.has("candidates")) setting_flags += " --candidates " + std::to_string(settings.steps_per_start);
  if (args.has("seed")) setting_flags += " --seed " + std::to_string(settings.seed);
  if (args.has("descent-iterations"))
    setting_flags += " --descent-iterations " + std::to_string(settings.descent.max_iterations);
  if (progressive) setting_flags += " --progressive";

  std::string list;
  for (uint32_t n : sizes) list += (list.empty() ? "" : " ") + std::to_string(n);
  std::fprintf(stderr, "sbn-bake: sizes %s\n", list.c_str());
  for (uint32_t p : parents_added)
    std::fprintf(stderr, "sbn-bake: N=%u is added: the start of N=%u refines it (kept if current, even with --force)\n",
                 p, 4 * p);

  DeviceSession session = open_device(args);
  const Device& device = *session.device;
  // The output directory: created, locked for the whole run (a second bake waits), and
  // checked before any time is spent (util/file_set_commit.h).
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) throw UsageError("cannot write to directory '" + out + "'");
  const std::string dir = std::filesystem::absolute(out).string();
  std::unique_ptr<DirectoryLock> lock;
  try {
    lock = std::make_unique<DirectoryLock>(dir, DirectoryLock::Wait::Fail);
  } catch (const DirectoryBusy& e) {
    std::fprintf(stderr, "sbn-bake: --out %s is in use by another bake%s; waiting for it to finish\n", out.c_str(),
                 e.holder_pid > 0 ? (" (pid " + std::to_string(e.holder_pid) + ")").c_str() : "");
    lock = std::make_unique<DirectoryLock>(dir, DirectoryLock::Wait::Block);
  } catch (const std::runtime_error& e) {
    throw UsageError(std::string("--out: ") + e.what());
  }
  try {
    check_directory_replaceable(dir);
  } catch (const std::runtime_error& e) {
    throw UsageError(std::string("--out: ") + e.what());
  }
  {
    std::string cwd = std::filesystem::current_path().string() + "/",
                real = std::filesystem::canonical(dir).string() + "/";
    if (cwd.rfind(real, 0) == 0)
      std::fprintf(stderr,
                   "sbn-bake: note: the working directory is inside --out %s, which each write replaces "
                   "as a whole; 'cd %s' afterwards to see the new set\n",
                   out.c_str(), real.c_str());
  }
  nlohmann::json settings_json = {{"law", law_name(settings.law)},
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
                                  {"device", device.name()},
                                  {"tool_version", kVersion}};
  // Above fast_above the descent runs on the near-linear sum: its settings are part of those
  // sizes' settings (the smaller sizes keep the settings they were baked with).
  auto settings_for = [&](uint32_t n) {
    nlohmann::json j = settings_json;
    if (n > settings.fast_above)
      j["fast_descent"] = {{"above", settings.fast_above},
                           {"nodes", settings.fast_sum.nodes},
                           {"theta", settings.fast_sum.theta},
                           {"leaf_size", settings.fast_sum.leaf_size},
                           {"rebuild_spacings", settings.fast_rebuild_spacings},
                           {"max_iterations", std::min(settings.descent.max_iterations, settings.fast_iterations)},
                           {"start", "refined table of N/4, seeded shuffle"}};
    return j;
  };
  const PrefixWeights& pw = progressive_options.weights;
  nlohmann::json progressive_json = {
      {"method", "progressive"},
      {"first_level", progressive_options.first_level},
      {"growth", progressive_options.growth},
      {"insertion", progressive_options.insertion == Insertion::GreedySum ? "greedy-chord-sum" : "largest-gap"},
      {"pool", progressive_options.pool},
      {"candidates", progressive_options.candidates},
      {"reorder_passes", progressive_options.reorder_passes},
      {"weights",
       {{"min_prefix", pw.min_prefix},
        {"every_prefix", pw.every_prefix},
        {"power_of_two", pw.power_of_two},
        {"full_set", pw.full_set},
        {"block", pw.block}}},
      {"emphasis",
       {{"rounds", progressive_options.emphasis_rounds},
        {"power", progressive_options.emphasis_power},
        {"targets",
         {{"prefix", progressive_options.targets.prefix},
          {"block", progressive_options.targets.block},
          {"power_of_two_to_standalone", progressive_options.targets.power},
          {"full_to_standalone", progressive_options.targets.full},
          {"limit_power_scale", progressive_options.targets.limit_power_scale},
          {"full_limit_to_standalone", progressive_options.targets.full_limit}}}}},
      {"seed", progressive_options.seed},
      {"descent",
       {{"method", "lbfgs-double"},
        {"max_iterations", progressive_options.descent.max_iterations},
        {"objective_stall", progressive_options.descent.objective_stall},
        {"memory", progressive_options.descent.memory}}},
      {"tool_version", kVersion}};

  // Every table the directory holds now: kept unless re-baked below. A damaged one is
  // reported and re-baked if its size was asked for; otherwise the bake stops, since
  // rewriting the manifest without it would drop it silently.
  // Keyed by (N, progressive): a plain and a progressive table of one size live side by side.
  using Key = std::pair<uint32_t, bool>;
  std::map<Key, TableSetEntry> tables;
  std::map<Key, bool> current;
  std::set<Key> wanted;
  for (uint32_t n : sizes) wanted.insert({n, progressive});
  std::string manifest_path = dir + "/" + kManifestName;
  if (std::filesystem::exists(manifest_path)) {
    Manifest m;
    try {
      m = read_manifest(manifest_path);
    } catch (const std::exception& e) {
      throw UsageError(std::string(e.what()) +
                       "; its tables cannot be carried over, so nothing is baked (fix or move the manifest away)");
    }
    std::string unwanted;
    for (const auto& e : m.tables) {
      std::vector<std::string> problems = verify_table_entry(dir, e);
      if (!problems.empty()) {
        std::fprintf(stderr, "sbn-bake: N=%u (%s) is DAMAGED: %s%s\n", e.n, e.name.c_str(), problems[0].c_str(),
                     problems.size() > 1 ? (" (+" + std::to_string(problems.size() - 1) + " more)").c_str() : "");
        if (wanted.count({e.n, e.progressive}))
          std::fprintf(stderr, "sbn-bake: N=%u will be re-baked\n", e.n);
        else
          unwanted += (unwanted.empty() ? "" : ", ") + std::to_string(e.n);
        continue;
      }
      TableLoad load = load_table(dir + "/" + e.bin);
      TableSetEntry b;
      b.table = Table{e.n, e.qs, e.energy, e.law, load.table.encoding, load.table.xyz, e.name, e.progressive};
      b.tuning = e.tuning;
      b.command = e.command;
      tables[{e.n, e.progressive}] = b;
      current[{e.n, e.progressive}] =
          e.tuning.value("settings", nlohmann::json()) == (e.progressive ? progressive_json : settings_for(e.n));
    }
    if (!unwanted.empty())
      throw UsageError("damaged table(s) N=" + unwanted + " in " + out + " are not in --sizes; add them to --sizes " +
                       "to re-bake them (nothing was changed)");
  }

  TableSetOptions opts{"sbn-bake --sizes " + args.get("sizes", "") + " --out " + out_arg + setting_flags, kVersion,
                       "spherical blue noise"};
  // The whole set as one transaction (write_table_set), after every size: an interrupted bake
  // keeps what it finished.
  auto write_all = [&] {
    std::vector<TableSetEntry> all;
    for (const auto& [key, entry] : tables) all.push_back(entry);
    write_table_set(dir, all, opts);
  };
  auto t0 = Clock::now();
  // Cost model for the time-left estimate: the all-pairs work, plus a fixed cost per size
  // (pipeline creation and shader compilation) worth about 450^2 pairs.
  // Above fast_above the sum is near-linear: about 3000 N log2 N pair-equivalents per size.
  auto cost = [&](uint32_t n) {
    return n > settings.fast_above ? 3000.0 * n * std::log2(double(n)) : double(n) * n + 2e5;
  };
  double work_total = 0, work_done = 0;
  for (uint32_t n : sizes) work_total += cost(n);
  int failures = 0;
  for (size_t idx = 0; idx < sizes.size(); ++idx) {
    uint32_t n = sizes[idx];
    const bool added = std::count(parents_added.begin(), parents_added.end(), n) > 0;
    if ((!force || added) && current[{n, progressive}]) {
      std::fprintf(stderr, "[%zu/%zu] N=%u current, kept (%s)\n", idx + 1, sizes.size(), n,
                   added ? "a start's parent: --force does not re-bake it" : "--force re-bakes");
      work_done += cost(n);
      continue;
    }
    if (progressive) {
      std::map<uint32_t, double> standalone;  // the plain tables beside it, for the prefix ratios
      for (const auto& [key, entry] : tables)
        if (!key.second) standalone[key.first] = entry.table.energy;
      progressive_options.log = [&](const std::string& line) {
        std::fprintf(stderr, "[%zu/%zu] N=%u progressive %s\n", idx + 1, sizes.size(), n, line.c_str());
      };
      ProgressiveBake pb = bake_progressive(n, progressive_options, standalone);
      double fib = energy(fibonacci_points(n));
      work_done += cost(n);
      const nlohmann::json& pre = pb.tuning["prefixes"];
      std::fprintf(stderr,
                   "[%zu/%zu] N=%u progressive E=%.6e (optimum ratio %.5f; prefixes k >= %u: worst %.4f at k=%u, "
                   "median %.4f) %.1fs\n",
                   idx + 1, sizes.size(), n, pb.energy, pb.energy / conjectured_optimum(n),
                   pre["from_k"].get<uint32_t>(), pre["worst_ratio_to_optimum"].get<double>(),
                   pre["worst_k"].get<uint32_t>(), pre["median_ratio_to_optimum"].get<double>(), pb.seconds);
      if (!(pb.energy < fib)) {
        std::fprintf(stderr,
                     "sbn-bake: N=%u: progressive energy %.6e is not below spherical Fibonacci's %.6e; not "
                     "written\n",
                     n, pb.energy, fib);
        ++failures;
        continue;
      }
      TableSetEntry b;
      b.table.n = n;
      b.table.qs = 0;  // no dynamics: the descent has no charge
      b.table.law = "chord";
      b.table.progressive = true;
      for (const auto& p : pb.points) b.table.xyz.insert(b.table.xyz.end(), {float(p.x), float(p.y), float(p.z)});
      b.table.energy = pb.energy;
      b.tuning = pb.tuning;
      b.tuning["settings"] = progressive_json;
      b.tuning["fibonacci_energy"] = fib;
      b.tuning["stages"] = nlohmann::json::array({{{"stage", "progressive-descent"}, {"method", "lbfgs-double"}}});
      b.command = "sbn-bake --sizes " + std::to_string(n) + " --out " + out_arg + setting_flags;
      tables[{n, true}] = b;
      write_all();
      continue;
    }
    auto progress = [&](const Candidate& c) {
      double elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
      if (c.fast)
        std::fprintf(stderr,
                     "[%zu/%zu] N=%u start=%s eq.4 descent on the near-linear sum: %u iterations, %u builds, %s, "
                     "E~%.6e (%.1fs elapsed)\n",
                     idx + 1, sizes.size(), n, c.start.c_str(), c.descent.iterations, c.builds, c.descent.stop.c_str(),
                     c.energy, elapsed);
      else if (c.descended)
        std::fprintf(stderr, "[%zu/%zu] N=%u start=%s eq.4 descent: %u iterations, %s, E=%.6e (%.1fs elapsed)\n",
                     idx + 1, sizes.size(), n, c.start.c_str(), c.descent.iterations, c.descent.stop.c_str(), c.energy,
                     elapsed);
      else
        std::fprintf(stderr, "[%zu/%zu] N=%u start=%s qs=%.4g dynamics: %u iterations, %s, E=%.6e (%.1fs elapsed)\n",
                     idx + 1, sizes.size(), n, c.start.c_str(), c.qs, c.iterations, c.stop.c_str(), c.energy, elapsed);
    };
    const bool fast = n > settings.fast_above;
    Points parent;
    if (fast) {
      auto it = tables.find({refinement_parent(n), false});
      if (it == tables.end()) {
        std::fprintf(stderr, "sbn-bake: N=%u: the table of N=%u that its start refines was not baked; not written\n", n,
                     refinement_parent(n));
        ++failures;
        continue;
      }
      for (size_t i = 0; i < it->second.table.xyz.size(); i += 3) {
        const auto& v = it->second.table.xyz;
        parent.push_back(glm::dvec3(v[i], v[i + 1], v[i + 2]));
      }
    }
    TuneResult r = tune_size(device, n, settings, progress, fast ? &parent : nullptr);
    // At the fast sizes Fibonacci's energy comes from the approximate sum (its ratio to the
    // optimum is ~1% above the tables', far beyond the sum's error); the table's is exact.
    double fib = fast ? energy_fast(fibonacci_points(n), settings.fast_sum) : energy(fibonacci_points(n));
    work_done += cost(n);
    double elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
    double left = work_done > 0 ? elapsed * (work_total - work_done) / work_done : 0;
    std::fprintf(stderr, "[%zu/%zu] N=%u best qs=%.4g E=%.6e (Fibonacci %.6e, optimum ratio %.5f) %.1fs, ~%.0fs left\n",
                 idx + 1, sizes.size(), n, r.best.qs, r.best.energy, fib, r.best.energy / conjectured_optimum(n),
                 r.seconds, left);
    if (!(r.best.energy < fib)) {
      std::fprintf(stderr, "sbn-bake: N=%u: best energy %.6e is not below spherical Fibonacci's %.6e; not written\n", n,
                   r.best.energy, fib);
      ++failures;
      continue;
    }
    TableSetEntry b;
    b.table.n = n;
    b.table.qs = r.best.qs;
    b.table.law = std::string(law_name(settings.law));
    b.table.xyz.reserve(3 * n);
    Points unit;
    for (const auto& p : r.points) {
      glm::vec3 f(p);
      b.table.xyz.insert(b.table.xyz.end(), {f.x, f.y, f.z});
      unit.push_back(glm::dvec3(f));
    }
    auto tc = Clock::now();
    b.table.energy = energy(unit);  // exact, on the stored floats: the one O(N^2) sum at the fast sizes
    const double exact_seconds = std::chrono::duration<double>(Clock::now() - tc).count();
    if (fast)
      std::fprintf(stderr, "[%zu/%zu] N=%u exact E=%.9e (optimum ratio %.5f; the approximate sum said %.9e) %.1fs\n",
                   idx + 1, sizes.size(), n, b.table.energy, b.table.energy / conjectured_optimum(n), r.best.energy,
                   exact_seconds);
    auto ms = [](double sec) { return std::round(sec * 1000) / 1000; };
    auto descent_json = [&](const DescentResult& d) {
      return nlohmann::json{{"iterations", d.iterations}, {"evaluations", d.evaluations},   {"stop", d.stop},
                            {"energy", d.energy_after},   {"gradient_rms", d.gradient_rms}, {"seconds", ms(d.seconds)}};
    };
    nlohmann::json tried = nlohmann::json::array();
    for (const auto& c : r.tried) {
      nlohmann::json t = {{"start", c.start},
                          {"qs", c.qs},
                          {"iterations", c.iterations},
                          {"stop", c.stop},
                          {"dynamics_energy", c.dynamics_energy},
                          {"seconds", ms(c.seconds)}};
      if (c.descended) t["descent"] = descent_json(c.descent);
      if (c.fast) t["descent"]["builds"] = c.builds;
      tried.push_back(t);
    }
    StructureReport st = fast ? measure_structure_large(unit, r.start) : measure_structure(unit, r.start);
    const Candidate& best = r.best;
    nlohmann::json descent_stage = {{"stage", "eq4-descent"}, {"method", "lbfgs-double"}};
    descent_stage.update(descent_json(best.descent));
    if (fast) {
      descent_stage["method"] = "lbfgs-double-fast-sum";
      descent_stage["builds"] = best.builds;
      descent_stage["energy_approximate"] = best.energy;
      descent_stage["energy"] = b.table.energy;
      descent_stage["exact_check_seconds"] = ms(exact_seconds);
    }
    nlohmann::json stages = fast ? nlohmann::json::array({descent_stage})
                                 : nlohmann::json::array({{{"stage", "paper-dynamics"},
                                                           {"law", law_name(settings.law)},
                                                           {"qs", best.qs},
                                                           {"iterations", best.iterations},
                                                           {"stop", best.stop},
                                                           {"energy", best.dynamics_energy},
                                                           {"seconds", ms(best.seconds)}},
                                                          descent_stage});
    b.tuning = {{"settings", settings_for(n)},
                {"start", best.start},
                {"stages", stages},
                {"iterations", best.iterations},
                {"structure",
                 {{"spectral_roughness", st.roughness},
                  {"roughness_judged", st.roughness_judged},
                  {"neighbour_memory", st.memory},
                  {"antipodal_fraction", st.antipodal},
                  {"structured", st.structured},
                  {"verdict", st.verdict}}},
                {"seconds", ms(r.seconds)},
                {"fibonacci_energy", fib},
                {"candidates", tried}};
    if (fast) {
      b.tuning["fibonacci_energy_sum"] = "approximate";
      const Table& pt = tables.at({refinement_parent(n), false}).table;
      b.tuning["parent"] = {{"n", pt.n}, {"energy", pt.energy}};
      b.tuning.update(large_set_figures(unit));
    }
    b.command = "sbn-bake --sizes " + std::to_string(n) + " --out " + out_arg + setting_flags;
    tables[{n, false}] = b;
    // Written after every size: an interrupted bake keeps what it finished.
    write_all();
  }
  double total = std::chrono::duration<double>(Clock::now() - t0).count();
  std::fprintf(stderr, "sbn-bake: %zu size(s) in %.1fs, %d failed, tables in %s\n", sizes.size(), total, failures,
               out.c_str());
  if (tables.empty()) return 1;
  // Re-write once so the index header and manifest exist even if every size was current.
  write_all();
  return failures ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) { return sbn::run_tool("sbn-bake", bake, argc, argv); }
