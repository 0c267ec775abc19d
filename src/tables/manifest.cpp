#include "tables/manifest.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <set>
#include <stdexcept>

#include "tables/sha256.h"
#include "tables/table_bin.h"
#include "tables/table_header.h"
#include "util/atomic_file.h"

namespace sbn {

using nlohmann::json;

namespace {

std::string hex64(uint64_t v) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "0x%016llx", static_cast<unsigned long long>(v));
  return buf;
}

json file_ref(const std::string& file, const std::string& bytes) { return {{"file", file}, {"sha256", sha256_hex(bytes)}}; }

void check_text(const std::string& what, const std::string& s) {
  if (s.empty()) throw std::invalid_argument(what + " is empty");
  for (char c : s)
    if (c < 0x20 || c > 0x7e) throw std::invalid_argument(what + " must be printable ASCII");
}

}  // namespace

std::map<std::string, std::string> render_table_set(std::vector<BakedTable> tables, const BakeOptions& options) {
  check_text("tool version", options.tool_version);
  std::sort(tables.begin(), tables.end(), [](const BakedTable& a, const BakedTable& b) {
    return a.table.n != b.table.n ? a.table.n < b.table.n : table_name(a.table) < table_name(b.table);
  });
  std::map<std::string, std::string> files;
  std::vector<Table> plain;
  json entries = json::array();
  for (const BakedTable& b : tables) {
    const Table& t = b.table;
    const std::string name = table_name(t), command = b.command.empty() ? options.command : b.command;
    if (files.count(name + ".bin")) throw std::invalid_argument("two tables are named '" + name + "'");
    std::string bin = encode_table_bin(t), header = render_table_header(t, command);
    if (!b.tuning.is_object()) throw std::invalid_argument("table " + name + ": tuning must be a JSON object");
    entries.push_back({{"name", name},
                       {"n", t.n},
                       {"law", t.law},
                       {"encoding", encoding_name(t.encoding)},
                       {"qs", t.qs},
                       {"energy", t.energy},
                       {"energy_ratio_to_optimum", t.energy / conjectured_optimum(t.n)},
                       {"checksum", hex64(table_checksum(t))},
                       {"bin", file_ref(name + ".bin", bin)},
                       {"header", file_ref(name + ".h", header)},
                       {"command", command},
                       {"tool_version", options.tool_version},
                       {"tuning", b.tuning}});
    files[name + ".bin"] = std::move(bin);
    files[name + ".h"] = std::move(header);
    plain.push_back(t);
  }
  std::string index = render_index_header(plain, options.command);
  json manifest = {{"format", "sbn-table-manifest"},
                   {"format_version", 1},
                   {"command", options.command},
                   {"tool_version", options.tool_version},
                   {"index_header", file_ref(kIndexHeaderName, index)},
                   {"tables", entries}};
  files[kIndexHeaderName] = std::move(index);
  // json objects are std::maps, so keys come out sorted; doubles print as shortest round-trip.
  files[kManifestName] = manifest.dump(2) + "\n";
  return files;
}

void write_table_set(const std::string& dir, std::vector<BakedTable> tables, const BakeOptions& options) {
  std::map<std::string, std::string> files = render_table_set(std::move(tables), options);
  std::filesystem::create_directories(dir);
  const std::filesystem::path root(dir);
  for (const auto& [name, bytes] : files)
    if (name != kManifestName) write_file_atomically((root / name).string(), bytes);
  write_file_atomically((root / kManifestName).string(), files.at(kManifestName));
}

namespace {

std::string plain_file_name(const json& ref, const std::string& where) {
  std::string f = ref.at("file").get<std::string>();
  if (f.empty() || f == "." || f == ".." || f.find_first_of("/\\") != std::string::npos)
    throw std::runtime_error(where + ": file '" + f + "' is not a plain file name");
  return f;
}

uint64_t parse_hex64(const std::string& s, const std::string& where) {
  char* end = nullptr;
  unsigned long long v = s.rfind("0x", 0) == 0 ? std::strtoull(s.c_str() + 2, &end, 16) : 0;
  if (s.size() != 18 || end != s.c_str() + s.size()) throw std::runtime_error(where + ": bad checksum '" + s + "'");
  return v;
}

}  // namespace

namespace {

// Throws std::runtime_error without the path (callers add it where needed).
Manifest parse_manifest(const std::string& text) {
  Manifest m;
  try {
    json j = json::parse(text);
    if (j.at("format").get<std::string>() != "sbn-table-manifest") throw std::runtime_error("not an sbn table manifest");
    if (j.at("format_version").get<int>() != 1)
      throw std::runtime_error("unsupported format_version " + j.at("format_version").dump());
    m.command = j.at("command").get<std::string>();
    m.tool_version = j.at("tool_version").get<std::string>();
    m.index_header = plain_file_name(j.at("index_header"), "index_header");
    m.index_sha256 = j.at("index_header").at("sha256").get<std::string>();
    for (const json& e : j.at("tables")) {
      ManifestEntry t;
      t.name = e.at("name").get<std::string>();
      t.n = e.at("n").get<uint32_t>();
      t.law = e.at("law").get<std::string>();
      t.encoding = e.at("encoding").get<std::string>();
      t.qs = e.at("qs").get<double>();
      t.energy = e.at("energy").get<double>();
      t.energy_ratio = e.at("energy_ratio_to_optimum").get<double>();
      t.checksum = parse_hex64(e.at("checksum").get<std::string>(), t.name);
      t.bin = plain_file_name(e.at("bin"), t.name);
      t.bin_sha256 = e.at("bin").at("sha256").get<std::string>();
      t.header = plain_file_name(e.at("header"), t.name);
      t.header_sha256 = e.at("header").at("sha256").get<std::string>();
      t.command = e.at("command").get<std::string>();
      t.tool_version = e.at("tool_version").get<std::string>();
      t.tuning = e.at("tuning");
      m.tables.push_back(std::move(t));
    }
  } catch (const json::exception& e) {
    throw std::runtime_error(e.what());
  }
  return m;
}

}  // namespace

Manifest read_manifest(const std::string& path) {
  std::string text = read_file_bytes(path);
  try {
    return parse_manifest(text);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

namespace {

// Problems with one listed table, each line prefixed with the file it concerns.
void verify_entry(const std::filesystem::path& root, const ManifestEntry& e, std::vector<std::string>& out) {
  std::string bin, header;
  try {
    bin = read_file_bytes((root / e.bin).string());
  } catch (const std::exception&) {
    out.push_back(e.bin + ": missing or unreadable");
    return;
  }
  if (std::string got = sha256_hex(bin); got != e.bin_sha256)
    out.push_back(e.bin + ": sha256 mismatch: manifest says " + e.bin_sha256 + ", file has " + got);
  TableLoad load = parse_table(bin.data(), bin.size());
  if (!load.ok()) {
    out.push_back(e.bin + ": " + load.message);
    return;
  }
  const LoadedTable& t = load.table;
  if (t.n != e.n) out.push_back(e.bin + ": N is " + std::to_string(t.n) + ", manifest says " + std::to_string(e.n));
  if (t.qs != e.qs) out.push_back(e.bin + ": qs is " + double_literal(t.qs) + ", manifest says " + double_literal(e.qs));
  if (encoding_name(t.encoding) != e.encoding) out.push_back(e.bin + ": encoding differs from the manifest's");
  if (t.checksum != e.checksum)
    out.push_back(e.bin + ": checksum " + hex64(t.checksum) + ", manifest says " + hex64(e.checksum));
  try {
    header = read_file_bytes((root / e.header).string());
  } catch (const std::exception&) {
    out.push_back(e.header + ": missing or unreadable");
    return;
  }
  if (std::string got = sha256_hex(header); got != e.header_sha256)
    out.push_back(e.header + ": sha256 mismatch: manifest says " + e.header_sha256 + ", file has " + got);
  try {
    HeaderFacts h = parse_table_header(header, e.name);
    if (h.n != t.n) out.push_back(e.header + ": N define is " + std::to_string(h.n) + ", .bin has " + std::to_string(t.n));
    if (h.checksum != t.checksum)
      out.push_back(e.header + ": CHECKSUM define is " + hex64(h.checksum) + ", .bin has " + hex64(t.checksum));
    if (h.xyz.size() != t.xyz.size() || std::memcmp(h.xyz.data(), t.xyz.data(), t.xyz.size() * sizeof(float)) != 0)
      out.push_back(e.header + ": points differ from " + e.bin);
  } catch (const std::exception& ex) {
    out.push_back(e.header + ": " + ex.what());
  }
}

}  // namespace

std::vector<std::string> verify_manifest(const std::string& manifest_path) {
  std::vector<std::string> out;
  Manifest m;
  try {
    m = parse_manifest(read_file_bytes(manifest_path));
  } catch (const std::exception& e) {
    return {e.what()};  // the caller names the manifest
  }
  const std::filesystem::path root = std::filesystem::path(manifest_path).parent_path();
  std::set<std::string> names;
  for (const ManifestEntry& e : m.tables) {
    if (!names.insert(e.name).second) out.push_back(std::string(kManifestName) + ": table '" + e.name + "' listed twice");
    verify_entry(root, e, out);
  }
  try {
    std::string got = sha256_hex(read_file_bytes((root / m.index_header).string()));
    if (got != m.index_sha256)
      out.push_back(m.index_header + ": sha256 mismatch: manifest says " + m.index_sha256 + ", file has " + got);
  } catch (const std::exception&) {
    out.push_back(m.index_header + ": missing or unreadable");
  }
  return out;
}

bool table_set_is_current(const std::string& dir) {
  const std::filesystem::path path = std::filesystem::path(dir) / kManifestName;
  return std::filesystem::exists(path) && verify_manifest(path.string()).empty();
}

}  // namespace sbn
