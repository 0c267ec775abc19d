// sbn-render-tables: writes the peer point sets sbn-render compares against (spherical
// Fibonacci, Hammersley, Sobol, LP, random) as tables through the project's table writer,
// so they reach the render shader through exactly the same generated headers as the baked
// SBN tables. Run by the build (src/render/render.cmake); files whose bytes are unchanged
// are not rewritten, so an unchanged table does not recompile its shaders.
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/args.h"
#include "metrics/energy.h"
#include "sets/named_sets.h"
#include "tables/manifest.h"
#include "util/atomic_file.h"
#include "util/read_file.h"

namespace {

const char* kHelp =
    "usage: sbn-render-tables --out DIR --sets fibonacci,hammersley,... --sizes 32,64 [--extra SET:N,...]\n"
    "                         [--seed S]\n"
    "Writes SET_NNNN.h/.bin, sbn_tables.h and manifest.json into DIR for every set and size\n"
    "(and each --extra pair). The random set uses --seed (default 1). Exit 0, or 2 on bad input.\n";

// A file that is missing or unreadable counts as different: it is rewritten.
bool holds(const std::filesystem::path& p, const std::string& bytes) {
  try {
    return sbn::read_file_bytes(p.string()) == bytes;
  } catch (const std::runtime_error&) {
    return false;
  }
}

int run(int argc, char** argv) {
  sbn::Args args(argc, argv, {"out", "sets", "sizes", "extra", "seed"}, {"help"});
  if (args.has("help")) {
    std::fputs(kHelp, stdout);
    return 0;
  }
  if (!args.has("out")) throw sbn::UsageError("--out DIR is required");
  const uint64_t seed = args.integer("seed", 1, 0, UINT64_MAX);
  std::vector<std::pair<std::string, uint32_t>> wanted;
  const std::vector<std::string> sets = sbn::split_list(args.get("sets", ""));
  if (!sets.empty())
    for (uint32_t n : args.integer_list("sizes", "", 1, sbn::kTableMaxN))
      for (const std::string& set : sets) wanted.emplace_back(set, n);
  for (const std::string& e : sbn::split_list(args.get("extra", ""))) {
    auto colon = e.find(':');
    if (colon == std::string::npos) throw sbn::UsageError("--extra wants SET:N, got '" + e + "'");
    wanted.emplace_back(e.substr(0, colon),
                        uint32_t(sbn::parse_integer("extra", e.substr(colon + 1), 1, sbn::kTableMaxN)));
  }
  if (wanted.empty()) throw sbn::UsageError("nothing to write (give --sets and --sizes)");
  std::string command = "sbn-render-tables";
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (i > 1 && std::string(argv[i - 1]) == "--out") a = "DIR";  // no build paths in the headers
    command += " " + a;
  }
  std::vector<sbn::TableSetEntry> tables;
  for (const auto& [set, n] : wanted) {
    sbn::Points pts = sbn::generate_named_set(set, n, seed);
    sbn::Table t;
    t.n = uint32_t(pts.size());
    t.qs = 0.0;
    t.energy = sbn::energy(pts);
    t.law = "peer-set:" + set;
    t.name = sbn::table_name(set, t.n);
    for (const auto& p : pts) {
      glm::dvec3 u = glm::normalize(p);
      t.xyz.insert(t.xyz.end(), {float(u.x), float(u.y), float(u.z)});
    }
    sbn::TableSetEntry b;
    b.table = std::move(t);
    b.tuning = {{"set", set}, {"seed", seed}};
    b.kind = set;  // "32 fibonacci points on the unit sphere"
    tables.push_back(std::move(b));
  }
  auto files = sbn::format_table_set(std::move(tables), {command, "sbn-render-tables 0.1.0", "peer-set"});
  const std::filesystem::path dir(args.get("out", ""));
  std::filesystem::create_directories(dir);
  int written = 0;
  for (const auto& [name, bytes] : files)
    if (name != sbn::kManifestName && !holds(dir / name, bytes)) {
      sbn::write_file_atomically((dir / name).string(), bytes);
      ++written;
    }
  if (!holds(dir / sbn::kManifestName, files.at(sbn::kManifestName))) {
    sbn::write_file_atomically((dir / sbn::kManifestName).string(), files.at(sbn::kManifestName));
    ++written;
  }
  std::printf("sbn-render-tables: %zu files in %s, %d rewritten\n", files.size(), dir.string().c_str(), written);
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return sbn::run_cli("sbn-render-tables", run, argc, argv); }
