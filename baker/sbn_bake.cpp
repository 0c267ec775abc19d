// sbn-bake: bakes one tuned spherical blue noise set per size into tables a renderer embeds.
// The command line is bake_options.*, the manifest's settings bake_settings_json.*, the
// entries plain_entry.* and progressive_entry.*, the progress lines bake_log.*.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>

#include "bake_log.h"
#include "bake_options.h"
#include "bake_settings_json.h"
#include "basin_hops.h"
#include "cli/args.h"
#include "cli/device_options.h"
#include "metrics/energy.h"
#include "plain_entry.h"
#include "progressive_bake.h"
#include "progressive_entry.h"
#include "public_starts.h"
#include "refined_start.h"
#include "set_command.h"
#include "sets/basic_sets.h"
#include "tables/manifest.h"
#include "tuner.h"
#include "util/conjectured_optimum.h"
#include "util/directory_lock.h"
#include "util/file_set_commit.h"

namespace {

using namespace sbn;

const char* kVersion = "sbn-bake 0.1.0";

std::string help() {
  return "usage: sbn-bake --sizes SPEC [--out DIR] [options]\n"
         "\n"
         "Bakes one spherical blue noise point set per size into DIR (default tables/). Each size:\n"
         "seeded random starts (structure-free), the paper's dynamics with qs tuned per size, then a\n"
         "double-precision descent of eq. 4 to a local minimum, a published set as one more start\n"
         "where the size has one, then basin hops from the lowest; the lowest energy is kept. Writes\n"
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
         "  --law L              " +
         law_help() +
         "\n"
         "  --iterations K       dynamics iteration limit per candidate (default 2000)\n"
         "  --candidates C       qs candidates on the first start (default 2)\n"
         "  --descent-iterations K  L-BFGS iteration limit of the eq. 4 descent (default 3000;\n"
         "                       with --progressive 300 per descent)\n"
         "  --seed S             seed of the first random start (default 1; more starts use S+1, ...)\n"
         "  --hops K             basin hops per chain, sizes up to 4096 (default: 40 in each of 4\n"
         "                       chains up to N = 256, 80 at 512, 8 at 1024, 3 at 2048, 1 above;\n"
         "                       0 for none)\n"
         "  --starts DIR         starting sets: published womersley_meNNNNN.txt and searched minima\n"
         "                       search_NNNNN.txt (default: the source tree's baker/starts; 'none'\n"
         "                       for none): one more candidate per file of the size\n"
         "  --force              re-bake sizes that are already current\n"
         "  --progressive        bake progressive tables instead (sbn_progressive_NNNN): every prefix\n"
         "                       of the first K points, K = 1..N, is a good K-point set\n"
         "                       (docs/progressive.md); the plain tables in DIR are kept\n";
}

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

struct OutputDirectory {
  std::string path;  // absolute
  std::unique_ptr<DirectoryLock> lock;
};

// The output directory: created, locked for the whole run (a second bake waits), and
// checked before any time is spent (util/file_set_commit.h).
OutputDirectory open_output_directory(const std::string& out) {
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) throw UsageError("cannot write to directory '" + out + "'");
  OutputDirectory d;
  d.path = std::filesystem::absolute(out).string();
  try {
    d.lock = std::make_unique<DirectoryLock>(d.path, DirectoryLock::Wait::Fail);
  } catch (const DirectoryBusy& e) {
    std::fprintf(stderr, "sbn-bake: --out %s is in use by another bake%s; waiting for it to finish\n", out.c_str(),
                 e.holder_pid > 0 ? (" (pid " + std::to_string(e.holder_pid) + ")").c_str() : "");
    d.lock = std::make_unique<DirectoryLock>(d.path, DirectoryLock::Wait::Block);
  } catch (const std::runtime_error& e) {
    throw UsageError(std::string("--out: ") + e.what());
  }
  try {
    check_directory_replaceable(d.path);
  } catch (const std::runtime_error& e) {
    throw UsageError(std::string("--out: ") + e.what());
  }
  std::string cwd = std::filesystem::current_path().string() + "/",
              real = std::filesystem::canonical(d.path).string() + "/";
  if (cwd.rfind(real, 0) == 0)
    std::fprintf(stderr,
                 "sbn-bake: note: the working directory is inside --out %s, which each write replaces "
                 "as a whole; 'cd %s' afterwards to see the new set\n",
                 out.c_str(), real.c_str());
  return d;
}

// Keyed by (N, progressive): a plain and a progressive table of one size live side by side.
using Key = std::pair<uint32_t, bool>;

struct ExistingTables {
  std::map<Key, TableSetEntry> tables;
  std::map<Key, bool> current;  // its stored settings are the ones this run would use
  std::string command;          // the set's regenerating command
};

// Every table the directory holds now: kept unless re-baked. A damaged one is reported and
// re-baked if its size was asked for; otherwise the bake stops, since rewriting the manifest
// without it would drop it silently.
ExistingTables read_existing_tables(const std::string& dir, const BakeOptions& o,
                                    const std::function<nlohmann::json(const ManifestEntry&)>& settings_for) {
  ExistingTables x;
  std::string manifest_path = dir + "/" + kManifestName;
  if (!std::filesystem::exists(manifest_path)) return x;
  Manifest m;
  try {
    m = read_manifest(manifest_path);
  } catch (const std::exception& e) {
    throw UsageError(std::string(e.what()) +
                     "; its tables cannot be carried over, so nothing is baked (fix or move the manifest away)");
  }
  x.command = m.command;
  std::set<Key> wanted;
  for (uint32_t n : o.sizes) wanted.insert({n, o.progressive});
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
    x.tables[{e.n, e.progressive}] = b;
    x.current[{e.n, e.progressive}] = e.tuning.value("settings", nlohmann::json()) == settings_for(e);
  }
  if (!unwanted.empty())
    throw UsageError("damaged table(s) N=" + unwanted + " in " + o.out + " are not in --sizes; add them to --sizes " +
                     "to re-bake them (nothing was changed)");
  return x;
}

// One run of the bake: the options, the tables so far, and the clock of the time-left estimate.
struct BakeRun {
  const BakeOptions& o;
  const Device& device;
  std::string dir;
  std::map<Key, TableSetEntry> tables;
  std::string previous_command;                            // the set's, before this run
  std::map<uint32_t, std::vector<PublicStart>> published;  // the baker/starts sets of the sizes asked for
  Clock::time_point t0 = Clock::now();
  double work_total = 0, work_done = 0;

  // Cost model for the time-left estimate: the all-pairs work of the starts and of each hop
  // (a hop's descent to convergence costs about two starts), plus a fixed cost per size
  // (pipeline creation and shader compilation) worth about 450^2 pairs. Above fast_above the
  // sum is near-linear: about 40 N log2 N pair-equivalents per size (the 16384 bake took a
  // sixth of the 4096 one).
  double cost(uint32_t n) const {
    if (n > o.settings.fast_above) return 40.0 * n * std::log2(double(n));
    return double(n) * n * (1 + 2.0 * hop_chains(n) * hops_at(o.settings, n)) + 2e5;
  }
  const std::vector<PublicStart>& starts(uint32_t n) const {
    static const std::vector<PublicStart> none;
    auto it = published.find(n);
    return it == published.end() ? none : it->second;
  }
  nlohmann::json plain_settings(uint32_t n) const {
    return plain_settings_json(o.settings, n, device.name(), kVersion, starts(n));
  }
  std::string command(uint32_t n) const {
    return to_string(BakeCommand{std::to_string(n), o.out_arg, o.setting_flags});
  }
  // The whole set as one transaction (write_table_set), after every size: an interrupted bake
  // keeps what it finished.
  void write_all() const {
    std::vector<TableSetEntry> all;
    bool covers_set = true;
    for (const auto& [key, entry] : tables) {
      all.push_back(entry);
      covers_set =
          covers_set && key.second == o.progressive && std::count(o.sizes.begin(), o.sizes.end(), key.first) > 0;
    }
    const BakeCommand command{o.sizes_spec, o.out_arg, o.setting_flags};
    write_table_set(dir, all,
                    {set_command_after(previous_command, command, covers_set), kVersion, "spherical blue noise"});
  }
};

// The baker/starts sets of the sizes asked for (read before any work: a damaged file is an error).
std::map<uint32_t, std::vector<PublicStart>> published_starts(const BakeOptions& o) {
  std::map<uint32_t, std::vector<PublicStart>> found;
  if (o.progressive || o.starts_dir.empty()) return found;
  for (uint32_t n : o.sizes) {
    try {
      found.emplace(n, find_starts(o.starts_dir, n));
    } catch (const std::runtime_error& e) {
      throw UsageError(std::string("--starts: ") + e.what());
    }
  }
  return found;
}

// The plain tables' energies by size: a progressive table's power-of-two targets and ratios.
std::map<uint32_t, double> standalone_energies(const BakeRun& run) {
  std::map<uint32_t, double> standalone;
  for (const auto& [key, entry] : run.tables)
    if (!key.second) standalone[key.first] = entry.table.energy;
  return standalone;
}

// Returns false when the result was not written (its median prefix not below the greedy
// sequence's: a progressive table that does not beat the one-line rule has no use).
bool bake_progressive_size(BakeRun& run, const SizeLog& log) {
  const uint32_t n = log.n;
  const std::map<uint32_t, double> standalone = standalone_energies(run);
  ProgressiveOptions options = run.o.progressive_options;
  options.log = [&](const std::string& line) { log.print("progressive %s", line.c_str()); };
  ProgressiveBake pb = bake_progressive(n, options, standalone);
  double fib = energy(fibonacci_points(n));
  run.work_done += run.cost(n);
  const nlohmann::json& pre = pb.tuning["prefixes"];
  log.print(
      "progressive E=%.6e (optimum ratio %.5f; prefixes k >= %u: worst %.4f at k=%u, median %.4f; greedy "
      "sequence median %.4f) %.1fs",
      pb.energy, pb.energy / conjectured_optimum(n), pre["from_k"].get<uint32_t>(),
      pre["worst_ratio_to_optimum"].get<double>(), pre["worst_k"].get<uint32_t>(),
      pre["median_ratio_to_optimum"].get<double>(), pb.greedy_median_ratio, pb.seconds);
  if (!beats_greedy_sequence(pb)) {
    std::fprintf(stderr,
                 "sbn-bake: N=%u: progressive median prefix ratio %.5f is not below the greedy sequence's %.5f; not "
                 "written\n",
                 n, pb.median_ratio, pb.greedy_median_ratio);
    return false;
  }
  TableSetEntry b = progressive_entry(pb, n, progressive_settings_json(run.o.progressive_options, kVersion), fib);
  b.command = run.command(n);
  run.tables[{n, true}] = b;
  run.write_all();
  return true;
}

// Above fast_above a table is current only while the table its start refined is the one it
// records (a re-baked parent would otherwise leave it unreproducible from the set).
bool parent_unchanged(const BakeRun& run, uint32_t n) {
  if (run.o.progressive || n <= run.o.settings.fast_above) return true;
  auto self = run.tables.find({n, false}), parent = run.tables.find({refinement_parent(n), false});
  if (self == run.tables.end() || parent == run.tables.end()) return false;
  // The manifest is input: a record of the wrong shape or type means "not current", not a throw.
  const nlohmann::json& tuning = self->second.tuning;
  if (!tuning.is_object() || !tuning.contains("parent") || !tuning["parent"].is_object()) return false;
  const nlohmann::json& p = tuning["parent"];
  auto energy = p.find("energy"), size = p.find("n");
  return energy != p.end() && energy->is_number() && size != p.end() && size->is_number_unsigned() &&
         energy->get<double>() == parent->second.table.energy && size->get<uint64_t>() == parent->second.table.n;
}

// A progressive table aims its power-of-two prefixes at the plain tables beside it: it is
// current only while they give the targets it recorded (a re-baked plain table moves them).
bool standalone_unchanged(const BakeRun& run, uint32_t n) {
  if (!run.o.progressive) return true;
  auto self = run.tables.find({n, true});
  if (self == run.tables.end()) return false;
  const nlohmann::json& tuning = self->second.tuning;
  if (!tuning.is_object() || !tuning.contains("standalone_ratios_targeted")) return false;
  return tuning["standalone_ratios_targeted"] ==
         standalone_ratios_targeted(n, run.o.progressive_options, standalone_energies(run));
}

// Returns false when the result was not written (not below spherical Fibonacci).
bool bake_plain_size(BakeRun& run, const SizeLog& log) {
  const uint32_t n = log.n;
  const TuneSettings& settings = run.o.settings;
  auto progress = [&](const Candidate& c) { log.candidate(c, seconds_since(run.t0)); };
  const bool fast = n > settings.fast_above;
  const Table* parent_table = nullptr;
  Points parent;
  if (fast) {
    auto it = run.tables.find({refinement_parent(n), false});
    if (it == run.tables.end()) {
      std::fprintf(stderr, "sbn-bake: N=%u: the table of N=%u that its start refines was not baked; not written\n", n,
                   refinement_parent(n));
      return false;
    }
    parent_table = &it->second.table;
    for (size_t i = 0; i + 2 < parent_table->xyz.size(); i += 3)
      parent.push_back(glm::dvec3(parent_table->xyz[i], parent_table->xyz[i + 1], parent_table->xyz[i + 2]));
  }
  TuneInputs inputs;
  if (fast) inputs.parent = &parent;
  for (const PublicStart& p : run.starts(n)) inputs.starts.push_back({p.name, &p.points});
  TuneResult r = tune_size(run.device, n, settings, progress, inputs);
  // At the fast sizes Fibonacci's energy comes from the approximate sum (its ratio to the
  // optimum is ~1% above the tables', far beyond the sum's error); the table's is exact.
  double fib = fast ? energy_fast(fibonacci_points(n), settings.fast_sum) : energy(fibonacci_points(n));
  run.work_done += run.cost(n);
  double elapsed = seconds_since(run.t0);
  double left = run.work_done > 0 ? elapsed * (run.work_total - run.work_done) / run.work_done : 0;
  log.print("best qs=%.4g E=%.6e (Fibonacci %.6e, optimum ratio %.5f) %.1fs, ~%.0fs left", r.best.qs, r.best.energy,
            fib, r.best.energy / conjectured_optimum(n), r.seconds, left);
  if (!(r.best.energy < fib)) {
    std::fprintf(stderr, "sbn-bake: N=%u: best energy %.6e is not below spherical Fibonacci's %.6e; not written\n", n,
                 r.best.energy, fib);
    return false;
  }
  StoredTable stored = plain_table(r, n, settings.law);
  if (fast)
    log.print("exact E=%.9e (optimum ratio %.5f; the approximate sum said %.9e) %.1fs", stored.table.energy,
              stored.table.energy / conjectured_optimum(n), r.best.energy, stored.exact_seconds);
  TableSetEntry b;
  b.tuning = plain_tuning_json(r, stored.unit, settings.law,
                               {run.plain_settings(n), fib, stored.table.energy, stored.exact_seconds, fast,
                                fast ? parent_table->n : 0, fast ? parent_table->energy : 0});
  b.table = std::move(stored.table);
  b.command = run.command(n);
  run.tables[{n, false}] = b;
  run.write_all();  // after every size: an interrupted bake keeps what it finished
  return true;
}

int bake(int argc, char** argv) {
  std::set<std::string> options = bake_option_names(), flags = bake_flag_names();
  add_device_options(options, flags);
  Args args(argc, argv, options, flags);
  if (answered_help_or_devices(args, help().c_str())) return 0;
  const BakeOptions o = parse_bake_options(args);
  std::string list;
  for (uint32_t n : o.sizes) {
    if (!list.empty()) list += ' ';
    list += std::to_string(n);
  }
  std::fprintf(stderr, "sbn-bake: sizes %s\n", list.c_str());
  for (uint32_t p : o.parents_added)
    std::fprintf(stderr, "sbn-bake: N=%u is added: the start of N=%u refines it (kept if current, even with --force)\n",
                 p, 4 * p);

  std::map<uint32_t, std::vector<PublicStart>> published = published_starts(o);  // bad input costs no time
  DeviceSession session = open_device(args);
  OutputDirectory out = open_output_directory(o.out);
  BakeRun run{o, *session.device, out.path};
  run.published = std::move(published);
  const nlohmann::json progressive_settings = progressive_settings_json(o.progressive_options, kVersion);
  ExistingTables existing = read_existing_tables(run.dir, o, [&](const ManifestEntry& e) {
    return e.progressive ? progressive_settings : run.plain_settings(e.n);
  });
  run.tables = std::move(existing.tables);
  run.previous_command = existing.command;
  run.t0 = Clock::now();
  for (uint32_t n : o.sizes) run.work_total += run.cost(n);
  int failures = 0;
  for (size_t idx = 0; idx < o.sizes.size(); ++idx) {
    const SizeLog log{idx + 1, o.sizes.size(), o.sizes[idx]};
    const bool added = std::count(o.parents_added.begin(), o.parents_added.end(), log.n) > 0;
    if ((!o.force || added) && existing.current[{log.n, o.progressive}] && parent_unchanged(run, log.n) &&
        standalone_unchanged(run, log.n)) {
      std::fprintf(stderr, "[%zu/%zu] N=%u current, kept (%s)\n", log.index, log.count, log.n,
                   added ? "a start's parent: --force does not re-bake it" : "--force re-bakes");
      run.work_done += run.cost(log.n);
      continue;
    }
    if (!(o.progressive ? bake_progressive_size(run, log) : bake_plain_size(run, log))) ++failures;
  }
  std::fprintf(stderr, "sbn-bake: %zu size(s) in %.1fs, %d failed, tables in %s\n", o.sizes.size(),
               seconds_since(run.t0), failures, o.out.c_str());
  if (run.tables.empty()) return 1;
  // Re-write once so the index header and manifest exist even if every size was current.
  run.write_all();
  return failures ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) { return sbn::run_tool("sbn-bake", bake, argc, argv); }
