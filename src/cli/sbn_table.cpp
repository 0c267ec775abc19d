// sbn-table: checks baked tables and prints their points. Links no Vulkan.
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "cli/args.h"
#include "tables/manifest.h"
#include "tables/table_export.h"
#include "tables/table_loader.h"
#include "tables/table_merge.h"
#include "util/atomic_file.h"
#include "util/directory_lock.h"
#include "util/hex.h"

namespace {

const char* kHelp =
    "usage: sbn-table verify FILE...\n"
    "       sbn-table dump FILE\n"
    "       sbn-table export --format csv|json|npy FILE --out OUT|-\n"
    "       sbn-table regenerate DIR\n"
    "       sbn-table merge DIR... --out DIR [--allow-mismatch]\n"
    "\n"
    "verify  checks each FILE: a .bin table (magic, version, endianness, sizes, checksums,\n"
    "        unit vectors) or a manifest.json (every listed file (.bin, .h, .hlsl, .wgsl)\n"
    "        exists, has the listed SHA-256, the .bin loads, and each derived file's N,\n"
    "        checksum and points match it). Prints 'FILE: ok ...' per good file and\n"
    "        'sbn-table: FILE: problem' per problem; exit code 0 if all are good, 2 otherwise.\n"
    "dump    prints one 'x y z' line per point of a .bin (9 significant digits).\n"
    "export  writes the points of a .bin to OUT (temporary file, then rename; '-' is stdout):\n"
    "        csv   'x,y,z' header line, one point per line (9 significant digits)\n"
    "        json  {\"n\", \"qs\", \"encoding\", \"checksum\", \"progressive\", \"points\": [[x, y, z], ...]}\n"
    "        npy   NumPy .npy, float32, shape (N, 3): numpy.load(OUT)\n"
    "regenerate  rewrites every derived file of the table set in DIR (headers, HLSL, WGSL,\n"
    "        sbn_tables.h, manifest.json) from its .bin files and the manifest's settings,\n"
    "        without re-running the simulation; the .bin files must verify and are kept\n"
    "        byte for byte. One transaction, as a bake writes. Same DIR, same bytes.\n"
    "merge   joins table sets baked apart (one size per machine) into the set --out DIR,\n"
    "        as one transaction. Every shard must verify first; shards baked by another\n"
    "        tool version, of another kind or with other settings are refused unless\n"
    "        --allow-mismatch; a table in two shards must be the same table.\n"
    "\n"
    "Exit codes: 0 ok, 2 bad usage or bad input.\n";

bool is_manifest(const std::string& path) { return path.size() >= 5 && path.compare(path.size() - 5, 5, ".json") == 0; }

// One line per problem; returns whether the file is good.
bool verify(const std::string& path) {
  if (is_manifest(path)) {
    std::vector<std::string> problems = sbn::verify_manifest(path);
    for (const std::string& p : problems) std::fprintf(stderr, "sbn-table: %s: %s\n", path.c_str(), p.c_str());
    if (problems.empty()) {
      size_t count = sbn::read_manifest(path).tables.size();
      std::printf("%s: ok (%zu tables)\n", path.c_str(), count);
    }
    return problems.empty();
  }
  sbn::TableLoad load = sbn::load_table(path);
  if (!load.ok()) {
    std::fprintf(stderr, "sbn-table: %s: %s\n", path.c_str(), load.message.c_str());
    return false;
  }
  const sbn::LoadedTable& t = load.table;
  std::printf("%s: ok (N=%u, %s, checksum %s)\n", path.c_str(), t.n,
              t.encoding == sbn::Encoding::Oct32 ? "oct32" : "float32", sbn::hex(t.checksum, 16).c_str());
  return true;
}

int dump(const std::string& path) {
  sbn::TableLoad load = sbn::load_table(path);
  if (!load.ok()) throw sbn::UsageError(path + ": " + load.message);
  const std::vector<float>& v = load.table.xyz;
  for (size_t i = 0; i + 2 < v.size(); i += 3) std::printf("%.9g %.9g %.9g\n", v[i], v[i + 1], v[i + 2]);
  return 0;
}

int export_file(const sbn::Args& args, const std::string& path) {
  if (!args.has("format")) throw sbn::UsageError("export needs --format csv, json or npy");
  if (!args.has("out")) throw sbn::UsageError("export needs --out OUT");
  sbn::ExportFormat format;
  try {
    format = sbn::parse_export_format(args.get("format", ""));
  } catch (const std::invalid_argument& e) {
    throw sbn::UsageError(std::string("--format: ") + e.what());
  }
  sbn::TableLoad load = sbn::load_table(path);
  if (!load.ok()) throw sbn::UsageError(path + ": " + load.message);
  const std::string out = args.get("out", ""), bytes = sbn::export_table(load.table, format);
  if (out == "-") {  // stdout: written in full or reported, never a file named "-"
    if (std::fwrite(bytes.data(), 1, bytes.size(), stdout) != bytes.size() || std::fflush(stdout) != 0)
      throw std::runtime_error("writing to stdout failed");
    return 0;
  }
  if (out.empty()) throw sbn::UsageError("--out: empty file name (use - for stdout)");
  sbn::write_file_atomically(out, bytes);
  return 0;
}

// The derived files of DIR's table set, written anew from its .bin files.
int regenerate(const std::string& dir) {
  if (!std::filesystem::is_regular_file(std::filesystem::path(dir) / sbn::kManifestName))
    throw sbn::UsageError(dir + ": no " + std::string(sbn::kManifestName) + " here");
  sbn::DirectoryLock lock(dir);  // no bake may write DIR between the read and the write
  sbn::ManifestTableSet set;
  try {
    set = sbn::table_set_from_bins(dir);
  } catch (const std::runtime_error& e) {
    throw sbn::UsageError(dir + ": " + e.what() + " (nothing was changed)");
  }
  sbn::write_table_set(dir, set.tables, set.options);
  std::vector<std::string> problems = sbn::verify_manifest((std::filesystem::path(dir) / sbn::kManifestName).string());
  if (!problems.empty()) throw std::runtime_error(dir + ": the regenerated set does not verify: " + problems[0]);
  std::printf("%s: regenerated the derived files of %zu tables\n", dir.c_str(), set.tables.size());
  return 0;
}

// The shards in --out as one table set; a refusal is exit 2 with nothing written.
int merge(const sbn::Args& args, const std::vector<std::string>& shards) {
  if (!args.has("out")) throw sbn::UsageError("merge needs --out DIR");
  const std::string out = args.get("out", "");
  if (out.empty() || out == "-") throw sbn::UsageError("--out: merge writes a directory");
  std::string command = "sbn-table merge";
  for (const std::string& s : shards) command += " " + s;
  command += " --out " + out + (args.has("allow-mismatch") ? " --allow-mismatch" : "");
  size_t count = 0;
  try {
    count = sbn::merge_table_sets(shards, out, {args.has("allow-mismatch"), command});
  } catch (const sbn::MergeRefused& e) {
    throw sbn::UsageError(std::string(e.what()) + " (nothing was written)");
  } catch (const std::invalid_argument& e) {  // the command text (it goes into every header)
    throw sbn::UsageError(e.what());
  }
  std::printf("%s: merged %zu tables from %zu shards\n", out.c_str(), count, shards.size());
  return 0;
}

int run(int argc, char** argv) {
  sbn::Args args(argc, argv, {"format", "out"}, {"help", "allow-mismatch"});
  if (args.has("help")) {
    std::printf("%s", kHelp);
    return 0;
  }
  const std::vector<std::string>& pos = args.positional();
  if (pos.empty()) throw sbn::UsageError("missing command: verify, dump, export, regenerate or merge (see --help)");
  const std::string& command = pos[0];
  if (command == "merge") {
    if (args.has("format")) throw sbn::UsageError("--format belongs to export");
    if (pos.size() < 2) throw sbn::UsageError("merge needs at least one shard DIR");
    return merge(args, std::vector<std::string>(pos.begin() + 1, pos.end()));
  }
  if (args.has("allow-mismatch")) throw sbn::UsageError("--allow-mismatch belongs to merge");
  if (command != "export" && (args.has("format") || args.has("out")))
    throw sbn::UsageError("--format and --out belong to export");
  if (command == "verify") {
    if (pos.size() < 2) throw sbn::UsageError("verify needs at least one FILE");
    bool all_good = true;
    for (size_t i = 1; i < pos.size(); ++i) all_good = verify(pos[i]) && all_good;
    return all_good ? 0 : 2;
  }
  if (command == "dump") {
    if (pos.size() != 2) throw sbn::UsageError("dump takes exactly one FILE");
    return dump(pos[1]);
  }
  if (command == "export") {
    if (pos.size() != 2) throw sbn::UsageError("export takes exactly one FILE");
    return export_file(args, pos[1]);
  }
  if (command == "regenerate") {
    if (pos.size() != 2) throw sbn::UsageError("regenerate takes exactly one DIR");
    return regenerate(pos[1]);
  }
  throw sbn::UsageError("unknown command '" + command + "' (expected verify, dump, export, regenerate or merge)");
}

}  // namespace

int main(int argc, char** argv) { return sbn::run_cli("sbn-table", run, argc, argv); }
