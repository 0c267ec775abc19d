#include "tables/manifest.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <set>
#include <stdexcept>

#include "tables/sha256.h"
#include "tables/table_bin.h"
#include "tables/table_files.h"
#include "tables/table_header.h"
#include "util/conjectured_optimum.h"
#include "util/directory_lock.h"
#include "util/file_set_commit.h"
#include "util/hex.h"
#include "util/json_guard.h"

namespace sbn {

using nlohmann::json;

namespace {

json file_ref(const std::string& file, const std::string& bytes) {
  return {{"file", file}, {"sha256", sha256_hex(bytes)}};
}

void check_text(const std::string& what, const std::string& s) {
  if (s.empty()) throw std::invalid_argument(what + " is empty");
  for (char c : s)
    if (c < 0x20 || c > 0x7e) throw std::invalid_argument(what + " must be printable ASCII");
}

}  // namespace

std::map<std::string, std::string> format_table_set(std::vector<TableSetEntry> tables, const TableSetOptions& options) {
  check_text("tool version", options.tool_version);
  const std::string tool = options.tool_version.substr(0, options.tool_version.find(' '));
  std::sort(tables.begin(), tables.end(), [](const TableSetEntry& a, const TableSetEntry& b) {
    return a.table.n != b.table.n ? a.table.n < b.table.n : table_name(a.table) < table_name(b.table);
  });
  std::map<std::string, std::string> files;
  std::vector<Table> plain;
  json entries = json::array();
  for (const TableSetEntry& b : tables) {
    const Table& t = b.table;
    const std::string name = table_name(t), command = b.command.empty() ? options.command : b.command;
    const std::string kind = b.kind.empty() ? options.kind : b.kind;
    if (files.count(name + ".bin")) throw std::invalid_argument("two tables are named '" + name + "'");
    if (!b.tuning.is_object()) throw std::invalid_argument("table " + name + ": tuning must be a JSON object");
    json listed = json::array();
    for (const TableFileForm& form : table_file_forms()) {
      std::string bytes = form.format(t, {tool, kind, command});
      const std::string file = name + form.extension;
      listed.push_back({{"file", file}, {"kind", form.kind}, {"sha256", sha256_hex(bytes)}});
      files[file] = std::move(bytes);
    }
    entries.push_back({{"name", name},
                       {"n", t.n},
                       {"law", t.law},
                       {"kind", kind},
                       {"encoding", encoding_name(t.encoding)},
                       {"qs", t.qs},
                       {"energy", t.energy},
                       {"energy_ratio_to_optimum", t.energy / conjectured_optimum(t.n)},
                       {"checksum", hex(table_checksum(t), 16)},
                       {"files", listed},
                       {"command", command},
                       {"tool_version", options.tool_version},
                       {"tuning", b.tuning}});
    if (t.progressive) entries.back()["progressive"] = true;  // absent for plain tables
    if (!t.progressive) plain.push_back(t);  // the index lists one table per N; include a progressive header by name
  }
  std::string index = format_index_header(plain, {tool, options.kind, options.command});
  json manifest = {{"format", "sbn-table-manifest"},
                   {"format_version", 1},
                   {"command", options.command},
                   {"kind", options.kind},
                   {"tool_version", options.tool_version},
                   {"index_header", file_ref(kIndexHeaderName, index)},
                   {"tables", entries}};
  files[kIndexHeaderName] = std::move(index);
  // json objects are std::maps, so keys come out sorted; doubles print as shortest round-trip.
  files[kManifestName] = manifest.dump(2) + "\n";
  return files;
}

void write_table_set(const std::string& dir, std::vector<TableSetEntry> tables, const TableSetOptions& options) {
  std::map<std::string, std::string> files = format_table_set(std::move(tables), options);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create directory '" + dir + "': " + ec.message());
  // One directory for the lock, the reads and the writes: the kernel's resolution of dir
  // ("sl/../tables" is the parent of sl's target, not the "tables" beside sl).
  const std::string real = std::filesystem::canonical(dir, ec).string();
  if (ec) throw std::runtime_error("cannot resolve directory '" + dir + "': " + ec.message());
  DirectoryLock lock(real);  // re-entrant: sbn-bake already holds it for the whole run
  replace_directory_files(real, files, kManifestName);
}

namespace {

// Reads name inside the open directory dirfd: a regular file (a FIFO, device or directory
// is refused without blocking) of at most cap bytes. Throws std::runtime_error saying why.
std::string read_listed_file(int dirfd, const std::string& name, size_t cap) {
  int fd = open_committed(dirfd, name, O_RDONLY | O_CLOEXEC | O_NONBLOCK);  // the committed set, mid-commit too
  if (fd < 0) throw std::runtime_error("missing or unreadable");
  struct stat st;
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw std::runtime_error("not a regular file");
  }
  if (uint64_t(st.st_size) > cap) {
    ::close(fd);
    throw std::runtime_error("larger than any table file (" + std::to_string(st.st_size) + " bytes, limit " +
                             std::to_string(cap) + ")");
  }
  std::string bytes;
  char buf[1 << 16];
  for (;;) {
    ssize_t got = ::read(fd, buf, sizeof buf);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) {
      ::close(fd);
      throw std::runtime_error(std::string("read failed: ") + std::strerror(errno));
    }
    if (got == 0) break;
    bytes.append(buf, size_t(got));
    if (bytes.size() > cap) {  // it grew while we read
      ::close(fd);
      throw std::runtime_error("larger than any table file");
    }
  }
  ::close(fd);
  return bytes;
}

// The directory a manifest sits in, opened once: every listed file is then read from the
// same directory even if a bake swaps in a new set meanwhile.
int open_directory_of(const std::string& manifest_path) {
  std::string dir = std::filesystem::path(manifest_path).parent_path().string();
  int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error("cannot open directory of " + manifest_path + ": " + std::strerror(errno));
  return fd;
}

struct Fd {
  int fd;
  ~Fd() { ::close(fd); }
};

std::string plain_file_name(const json& ref, const std::string& where) {
  if (!ref.is_object()) throw std::runtime_error(where + ": file reference must be an object");
  const json& f = ref.at("file");
  if (!f.is_string()) throw std::runtime_error(where + ": file must be a string");
  std::string s = f.get<std::string>();
  if (s.empty() || s == "." || s == ".." || s.find_first_of("/\\") != std::string::npos)
    throw std::runtime_error(where + ": file '" + s + "' is not a plain file name");
  return s;
}

uint64_t parse_hex64(const std::string& s, const std::string& where) {
  char* end = nullptr;
  unsigned long long v = s.rfind("0x", 0) == 0 ? std::strtoull(s.c_str() + 2, &end, 16) : 0;
  if (s.size() != 18 || end != s.c_str() + s.size()) throw std::runtime_error(where + ": bad checksum '" + s + "'");
  return v;
}

// Typed fields: a wrong JSON type, a fraction, an out-of-range or non-finite number is an
// error, never a silent conversion (n = 4294967328 must not read as 32).
const json& member(const json& obj, const char* key, const std::string& where) {
  if (!obj.is_object()) throw std::runtime_error(where + " must be an object");
  auto it = obj.find(key);
  if (it == obj.end()) throw std::runtime_error(where + ": missing '" + key + "'");
  return *it;
}
std::string text(const json& obj, const char* key, const std::string& where) {
  const json& v = member(obj, key, where);
  if (!v.is_string()) throw std::runtime_error(where + ": '" + key + "' must be a string");
  return v.get<std::string>();
}
double number(const json& obj, const char* key, const std::string& where) {
  const json& v = member(obj, key, where);
  if (!v.is_number() || !std::isfinite(v.get<double>()))
    throw std::runtime_error(where + ": '" + key + "' must be a finite number");
  return v.get<double>();
}
uint64_t whole(const json& obj, const char* key, const std::string& where, uint64_t min, uint64_t max) {
  const json& v = member(obj, key, where);
  bool ok = v.is_number_unsigned() || (v.is_number_integer() && v.get<int64_t>() >= 0);
  uint64_t u = ok ? v.get<uint64_t>() : 0;
  if (!ok || u < min || u > max)
    throw std::runtime_error(where + ": '" + key + "' must be a whole number in " + std::to_string(min) + ".." +
                             std::to_string(max) + ", got " + v.dump());
  return u;
}

// Throws std::runtime_error without the path (callers add it where needed).
Manifest parse_manifest(const std::string& bytes) {
  Manifest m;
  // Before the parser: a deeply nested file must not reach nlohmann's recursive copies.
  if (std::string deep = json_depth_problem(bytes); !deep.empty()) throw std::runtime_error(deep);
  try {
    // A repeated key would silently keep the last value: refuse it.
    std::vector<std::set<std::string>> keys;
    auto no_duplicates = [&](int, json::parse_event_t event, json& parsed) {
      if (event == json::parse_event_t::object_start) keys.emplace_back();
      if (event == json::parse_event_t::object_end) keys.pop_back();
      if (event == json::parse_event_t::key && !keys.back().insert(parsed.get<std::string>()).second)
        throw std::runtime_error("key '" + parsed.get<std::string>() + "' appears twice");
      return true;
    };
    json j = json::parse(bytes, no_duplicates);
    if (!j.is_object() || text(j, "format", "manifest") != "sbn-table-manifest")
      throw std::runtime_error("not an sbn table manifest");
    const json& version = member(j, "format_version", "manifest");
    if (!version.is_number_integer() || version.get<int64_t>() != 1)
      throw std::runtime_error("unsupported format_version " + version.dump() + " (this reader reads 1)");
    m.command = text(j, "command", "manifest");
    m.tool_version = text(j, "tool_version", "manifest");
    if (j.contains("kind")) m.kind = text(j, "kind", "manifest");
    m.index_header = plain_file_name(member(j, "index_header", "manifest"), "index_header");
    m.index_sha256 = text(j.at("index_header"), "sha256", "index_header");
    const json& tables = member(j, "tables", "manifest");
    if (!tables.is_array()) throw std::runtime_error("'tables' must be an array");
    for (const json& e : tables) {
      ManifestEntry t;
      t.name = text(e, "name", "table entry");
      const std::string& w = t.name;
      t.n = uint32_t(whole(e, "n", w, 1, kTableMaxN));
      t.law = text(e, "law", w);
      t.encoding = text(e, "encoding", w);
      t.qs = number(e, "qs", w);
      t.energy = number(e, "energy", w);
      if (t.qs < 0 || t.energy < 0) throw std::runtime_error(w + ": qs and energy must not be negative");
      t.energy_ratio = number(e, "energy_ratio_to_optimum", w);
      t.checksum = parse_hex64(text(e, "checksum", w), w);
      if (e.contains("files")) {
        const json& files = e["files"];
        if (!files.is_array()) throw std::runtime_error(w + ": 'files' must be an array");
        for (const json& f : files)
          t.files.push_back({plain_file_name(f, w), text(f, "kind", w + " file"), text(f, "sha256", w + " file")});
      } else {  // before the list: exactly a "bin" and a "header" field
        for (const char* kind : {"bin", "header"})
          t.files.push_back({plain_file_name(member(e, kind, w), w), kind, text(e.at(kind), "sha256", w)});
      }
      std::set<std::string> kinds;
      for (const ManifestFile& f : t.files)
        if (!kinds.insert(f.kind).second) throw std::runtime_error(w + ": two files of kind '" + f.kind + "'");
      const ManifestFile* bin = t.file("bin");
      if (!bin) throw std::runtime_error(w + ": no file of kind 'bin'");
      t.bin = bin->file;
      if (e.contains("kind")) t.kind = text(e, "kind", w);
      t.command = text(e, "command", w);
      t.tool_version = text(e, "tool_version", w);
      t.tuning = member(e, "tuning", w);
      if (e.contains("progressive")) {
        if (!e["progressive"].is_boolean()) throw std::runtime_error(w + ": 'progressive' must be true or false");
        t.progressive = e["progressive"].get<bool>();
      }
      if (!t.tuning.is_object()) throw std::runtime_error(w + ": 'tuning' must be an object");
      m.tables.push_back(std::move(t));
    }
  } catch (const json::exception& e) {
    throw std::runtime_error(e.what());
  }
  return m;
}

std::string read_manifest_bytes(const std::string& path) {
  int fd = open_directory_of(path);
  Fd guard{fd};
  try {
    return read_listed_file(fd, std::filesystem::path(path).filename().string(), kMaxTextBytes);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

}  // namespace

Manifest read_manifest(const std::string& path) {
  std::string text = read_manifest_bytes(path);
  try {
    return parse_manifest(text);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

namespace {

// Problems with one listed table, each line prefixed with the file it concerns. The .bin
// first (SHA-256, loader, the manifest's claims), then every other listed file: SHA-256,
// then its form's check against the loaded .bin.
void verify_entry(int dirfd, const ManifestEntry& e, std::vector<std::string>& out) {
  const ManifestFile& bin_ref = *e.file("bin");  // read_manifest guarantees one
  std::string bin;
  try {
    bin = read_listed_file(dirfd, bin_ref.file, kMaxBinBytes);
  } catch (const std::exception& ex) {
    out.push_back(bin_ref.file + ": " + ex.what());
    return;
  }
  if (std::string got = sha256_hex(bin); got != bin_ref.sha256)
    out.push_back(bin_ref.file + ": sha256 mismatch: manifest says " + bin_ref.sha256 + ", file has " + got);
  TableLoad load = parse_table(bin.data(), bin.size());
  if (!load.ok()) {
    out.push_back(bin_ref.file + ": " + load.message);
    return;
  }
  const LoadedTable& t = load.table;
  auto bad_bin = [&](const std::string& what) { out.push_back(bin_ref.file + ": " + what); };
  if (t.n != e.n) bad_bin("N is " + std::to_string(t.n) + ", manifest says " + std::to_string(e.n));
  if (t.qs != e.qs) bad_bin("qs is " + double_literal(t.qs) + ", manifest says " + double_literal(e.qs));
  if (encoding_name(t.encoding) != e.encoding) bad_bin("encoding differs from the manifest's");
  if (bool(t.flags & kTableFlagProgressive) != e.progressive)
    bad_bin(e.progressive ? "not flagged progressive, manifest says it is"
                          : "flagged progressive, manifest says it is not");
  if (t.checksum != e.checksum) bad_bin("checksum " + hex(t.checksum, 16) + ", manifest says " + hex(e.checksum, 16));
  const TableFileClaims claims{e.name, e.energy, e.progressive};
  for (const ManifestFile& f : e.files) {
    if (f.kind == "bin") continue;
    const TableFileForm* form = find_table_file_form(f.kind);
    if (!form) {
      out.push_back(f.file + ": kind '" + f.kind + "' is unknown to this version, so its contents cannot be checked");
      continue;
    }
    std::string bytes;
    try {
      bytes = read_listed_file(dirfd, f.file, form->max_bytes);
    } catch (const std::exception& ex) {
      out.push_back(f.file + ": " + ex.what());
      continue;
    }
    if (std::string got = sha256_hex(bytes); got != f.sha256)
      out.push_back(f.file + ": sha256 mismatch: manifest says " + f.sha256 + ", file has " + got);
    std::vector<std::string> problems;
    form->check(bytes, claims, t, problems);
    for (const std::string& p : problems) out.push_back(f.file + ": " + p);
  }
}

}  // namespace

std::vector<std::string> verify_table_entry(const std::string& dir, const ManifestEntry& entry) {
  std::vector<std::string> out;
  int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return {dir + ": cannot open directory"};
  Fd guard{fd};
  verify_entry(fd, entry, out);
  return out;
}

namespace {

std::vector<std::string> verify_manifest_once(const std::string& manifest_path);

}  // namespace

std::vector<std::string> verify_manifest(const std::string& manifest_path) {
  // A write that commits while we read makes the files we saw a mix of two sets: read
  // again (a few times) when the directory's commit generation moved meanwhile.
  std::string dir = std::filesystem::path(manifest_path).parent_path().string();
  int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return verify_manifest_once(manifest_path);
  Fd guard{fd};
  const std::string manifest_name = std::filesystem::path(manifest_path).filename().string();
  std::vector<std::string> out;
  for (int attempt = 0; attempt < 50; ++attempt) {
    const std::string before = commit_generation(fd, manifest_name);
    out = verify_manifest_once(manifest_path);
    if (out.empty() || commit_generation(fd, manifest_name) == before) return out;
    ::usleep(20000);
  }
  return out;
}

namespace {

std::vector<std::string> verify_manifest_once(const std::string& manifest_path) {
  std::vector<std::string> out;
  Manifest m;
  int dirfd = -1;
  try {
    dirfd = open_directory_of(manifest_path);
    m = parse_manifest(
        read_listed_file(dirfd, std::filesystem::path(manifest_path).filename().string(), kMaxTextBytes));
  } catch (const std::exception& e) {
    if (dirfd >= 0) ::close(dirfd);
    return {e.what()};  // the caller names the manifest
  }
  Fd guard{dirfd};
  std::set<std::string> names;
  for (const ManifestEntry& e : m.tables) {
    if (!names.insert(e.name).second)
      out.push_back(std::string(kManifestName) + ": table '" + e.name + "' listed twice");
    verify_entry(dirfd, e, out);
  }
  try {
    std::string got = sha256_hex(read_listed_file(dirfd, m.index_header, kMaxTextBytes));
    if (got != m.index_sha256)
      out.push_back(m.index_header + ": sha256 mismatch: manifest says " + m.index_sha256 + ", file has " + got);
  } catch (const std::exception& e) {
    out.push_back(m.index_header + ": " + e.what());
  }
  return out;
}

}  // namespace

const ManifestFile* ManifestEntry::file(const std::string& kind) const {
  for (const ManifestFile& f : files)
    if (f.kind == kind) return &f;
  return nullptr;
}

namespace {

// What the points are, from the opening line of a header written before manifests had
// "kind": "<name>.h: <N> [progressive ]<kind> points on the unit sphere (...".
std::string kind_from_header(int dirfd, const ManifestEntry& e) {
  const ManifestFile* h = e.file("header");
  if (!h) throw std::runtime_error(e.name + ": the manifest names no kind and lists no header to read it from");
  std::string text = read_listed_file(dirfd, h->file, kMaxTextBytes);
  std::string line = text.substr(0, text.find('\n'));
  const std::string head = e.name + ".h: " + std::to_string(e.n) + (e.progressive ? " progressive " : " ");
  const std::string tail = " points on the unit sphere";
  size_t at = line.find(head), end = line.find(tail);
  if (line.size() < 3 || (line.compare(0, 3, "// ") != 0 && line.compare(0, 3, "/* ") != 0) || at != 3 ||
      end == std::string::npos || end <= at + head.size())
    throw std::runtime_error(h->file + ": cannot read the table kind from its first line");
  return line.substr(at + head.size(), end - at - head.size());
}

}  // namespace

ManifestTableSet table_set_from_bins(const std::string& dir) {
  const std::string manifest_path = (std::filesystem::path(dir) / kManifestName).string();
  Manifest m = read_manifest(manifest_path);
  int dirfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dirfd < 0) throw std::runtime_error(dir + ": cannot open directory");
  Fd guard{dirfd};
  ManifestTableSet set;
  for (const ManifestEntry& e : m.tables) {
    const ManifestFile& ref = *e.file("bin");
    std::string bin;
    try {
      bin = read_listed_file(dirfd, ref.file, kMaxBinBytes);
    } catch (const std::exception& ex) {
      throw std::runtime_error(ref.file + ": " + ex.what());
    }
    if (sha256_hex(bin) != ref.sha256) throw std::runtime_error(ref.file + ": sha256 differs from the manifest's");
    TableLoad load = parse_table(bin.data(), bin.size());
    if (!load.ok()) throw std::runtime_error(ref.file + ": " + load.message);
    const LoadedTable& t = load.table;
    if (t.n != e.n || t.qs != e.qs || t.checksum != e.checksum || encoding_name(t.encoding) != e.encoding ||
        bool(t.flags & kTableFlagProgressive) != e.progressive)
      throw std::runtime_error(ref.file + ": N, qs, encoding, checksum or progressive flag differ from the manifest's");
    TableSetEntry b;
    b.table = Table{e.n, e.qs, e.energy, e.law, t.encoding, t.xyz, e.name, e.progressive};
    b.tuning = e.tuning;
    b.command = e.command;
    b.kind = e.kind.empty() ? kind_from_header(dirfd, e) : e.kind;
    set.tables.push_back(std::move(b));
  }
  set.options.command = m.command;
  set.options.tool_version = m.tool_version;
  set.options.kind = m.kind;
  if (set.options.kind.empty()) {  // before "kind": the plain tables' kind (the index lists those)
    for (const TableSetEntry& b : set.tables)
      if (!b.table.progressive) set.options.kind = b.kind;
    if (set.options.kind.empty() && !set.tables.empty()) set.options.kind = set.tables.front().kind;
  }
  if (set.options.kind.empty()) throw std::runtime_error(manifest_path + ": no table to take the kind from");
  return set;
}

bool table_set_is_current(const std::string& dir) {
  const std::filesystem::path path = std::filesystem::path(dir) / kManifestName;
  return std::filesystem::exists(path) && verify_manifest(path.string()).empty();
}

}  // namespace sbn
