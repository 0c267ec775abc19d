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
    if (files.count(name + ".bin")) throw std::invalid_argument("two tables are named '" + name + "'");
    std::string bin = encode_table_bin(t),
                header = format_table_header(t, {tool, b.kind.empty() ? options.kind : b.kind, command});
    if (!b.tuning.is_object()) throw std::invalid_argument("table " + name + ": tuning must be a JSON object");
    entries.push_back({{"name", name},
                       {"n", t.n},
                       {"law", t.law},
                       {"encoding", encoding_name(t.encoding)},
                       {"qs", t.qs},
                       {"energy", t.energy},
                       {"energy_ratio_to_optimum", t.energy / conjectured_optimum(t.n)},
                       {"checksum", hex(table_checksum(t), 16)},
                       {"bin", file_ref(name + ".bin", bin)},
                       {"header", file_ref(name + ".h", header)},
                       {"command", command},
                       {"tool_version", options.tool_version},
                       {"tuning", b.tuning}});
    if (t.progressive) entries.back()["progressive"] = true;  // absent for plain tables: their bytes stay as they were
    files[name + ".bin"] = std::move(bin);
    files[name + ".h"] = std::move(header);
    if (!t.progressive) plain.push_back(t);  // the index lists one table per N; include a progressive header by name
  }
  std::string index = format_index_header(plain, {tool, options.kind, options.command});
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

// Largest file verify reads: a .bin of kTableMaxN float32 points, and for the text files
// (a header of 2^20 points is ~48 MB) 64 MiB. Anything bigger is refused unread.
constexpr size_t kMaxBinBytes = kTableHeaderBytes + size_t(kTableMaxN) * 12;
constexpr size_t kMaxTextBytes = size_t(64) << 20;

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
      t.bin = plain_file_name(member(e, "bin", w), w);
      t.bin_sha256 = text(e.at("bin"), "sha256", w);
      t.header = plain_file_name(member(e, "header", w), w);
      t.header_sha256 = text(e.at("header"), "sha256", w);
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

std::string upper(std::string s) {
  for (char& c : s)
    if (c >= 'a' && c <= 'z') c = char(c - 'a' + 'A');
  return s;
}

// The value of the first "#define MACRO value" line; false if there is none.
bool define_value(const std::string& header, const std::string& macro, std::string* value) {
  const std::string key = "\n#define " + macro + " ";
  size_t at = header.find(key);
  if (at == std::string::npos) return false;
  size_t begin = at + key.size(), end = header.find('\n', begin);
  *value = header.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
  return true;
}

// The header's own macros against the .bin and the manifest: _QS, _ENERGY, _CHECKSUM_HI
// and _LO, the include guard and the GLSL access macros (the points are checked elsewhere).
void verify_header_macros(const std::string& header, const ManifestEntry& e, const LoadedTable& t,
                          std::vector<std::string>& out) {
  const std::string M = upper(e.name);
  auto bad = [&](const std::string& what) { out.push_back(e.header + ": " + what); };
  if (header.find("#ifndef " + M + "_H\n#define " + M + "_H\n") == std::string::npos)
    bad("include guard " + M + "_H is missing");
  std::string v;
  auto check_double = [&](const std::string& macro, double want) {
    double got = 0;
    if (!define_value(header, macro, &v)) return bad("has no #define " + macro);
    auto r = std::from_chars(v.data(), v.data() + v.size(), got);
    if (r.ec != std::errc() || r.ptr != v.data() + v.size()) return bad("bad " + macro + " '" + v + "'");
    if (got != want) bad(macro + " is " + v + ", expected " + double_literal(want));
  };
  check_double(M + "_QS", t.qs);
  check_double(M + "_ENERGY", e.energy);
  uint64_t halves = 0;
  for (const char* half : {"_CHECKSUM_HI", "_CHECKSUM_LO"}) {
    uint32_t h = 0;
    bool ok = define_value(header, M + half, &v) && v.size() == 11 && v.rfind("0x", 0) == 0 && v.back() == 'u' &&
              std::from_chars(v.data() + 2, v.data() + 10, h, 16).ptr == v.data() + 10;
    if (!ok) return bad("bad or missing " + M + half);
    halves = halves << 32 | h;
  }
  if (halves != t.checksum) bad(M + "_CHECKSUM_HI/_LO give " + hex(halves, 16) + ", .bin has " + hex(t.checksum, 16));
  // GLSL: both paths, the const array (IN_BUFFER 0) and the storage buffer (IN_BUFFER 1),
  // each with its POINT(i); the buffer path also declares BUFFER.
  for (const char* path : {"0", "1"})
    if (header.find("\n#define " + M + "_IN_BUFFER " + path + "\n") == std::string::npos)
      bad(std::string("has no #define ") + M + "_IN_BUFFER " + path + " (GLSL)");
  size_t points = 0;
  for (size_t at = header.find("\n#define " + M + "_POINT(i) "); at != std::string::npos;
       at = header.find("\n#define " + M + "_POINT(i) ", at + 1))
    ++points;
  if (points != 2) bad("has " + std::to_string(points) + " #define " + M + "_POINT(i), expected 2 (GLSL)");
  if (!define_value(header, M + "_BUFFER", &v)) bad("has no #define " + M + "_BUFFER (GLSL)");
  const bool says_progressive = define_value(header, M + "_PROGRESSIVE", &v) && v == "1";
  if (says_progressive != e.progressive)
    bad(e.progressive ? "has no #define " + M + "_PROGRESSIVE 1" : "says PROGRESSIVE, manifest says it is not");
}

// Problems with one listed table, each line prefixed with the file it concerns.
void verify_entry(int dirfd, const ManifestEntry& e, std::vector<std::string>& out) {
  std::string bin, header;
  try {
    bin = read_listed_file(dirfd, e.bin, kMaxBinBytes);
  } catch (const std::exception& ex) {
    out.push_back(e.bin + ": " + ex.what());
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
  if (t.qs != e.qs)
    out.push_back(e.bin + ": qs is " + double_literal(t.qs) + ", manifest says " + double_literal(e.qs));
  if (encoding_name(t.encoding) != e.encoding) out.push_back(e.bin + ": encoding differs from the manifest's");
  if (bool(t.flags & kTableFlagProgressive) != e.progressive)
    out.push_back(e.bin + (e.progressive ? ": not flagged progressive, manifest says it is"
                                         : ": flagged progressive, manifest says it is not"));
  if (t.checksum != e.checksum)
    out.push_back(e.bin + ": checksum " + hex(t.checksum, 16) + ", manifest says " + hex(e.checksum, 16));
  try {
    header = read_listed_file(dirfd, e.header, kMaxTextBytes);
  } catch (const std::exception& ex) {
    out.push_back(e.header + ": " + ex.what());
    return;
  }
  if (std::string got = sha256_hex(header); got != e.header_sha256)
    out.push_back(e.header + ": sha256 mismatch: manifest says " + e.header_sha256 + ", file has " + got);
  try {
    HeaderFacts h = parse_table_header(header, e.name);
    if (h.n != t.n)
      out.push_back(e.header + ": N define is " + std::to_string(h.n) + ", .bin has " + std::to_string(t.n));
    if (h.checksum != t.checksum)
      out.push_back(e.header + ": CHECKSUM define is " + hex(h.checksum, 16) + ", .bin has " + hex(t.checksum, 16));
    if (h.xyz.size() != t.xyz.size() || std::memcmp(h.xyz.data(), t.xyz.data(), t.xyz.size() * sizeof(float)) != 0)
      out.push_back(e.header + ": points differ from " + e.bin);
  } catch (const std::exception& ex) {
    out.push_back(e.header + ": " + ex.what());
  }
  verify_header_macros(header, e, t, out);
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

bool table_set_is_current(const std::string& dir) {
  const std::filesystem::path path = std::filesystem::path(dir) / kManifestName;
  return std::filesystem::exists(path) && verify_manifest(path.string()).empty();
}

}  // namespace sbn
