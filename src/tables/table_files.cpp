#include "tables/table_files.h"

#include <charconv>
#include <cstring>
#include <stdexcept>

#include "tables/table_bin.h"
#include "util/hex.h"

namespace sbn {

// The forms beside the .bin and the C/C++/GLSL header, each in its own file.
extern const TableFileForm kHlslForm;  // table_hlsl.cpp
extern const TableFileForm kWgslForm;  // table_wgsl.cpp

namespace {

std::string format_bin(const Table& table, const HeaderOrigin&) { return encode_table_bin(table); }

// The value of the first "#define MACRO value" line; false if there is none.
bool define_value(const std::string& header, const std::string& macro, std::string* value) {
  return line_value(header, "\n#define " + macro + " ", value);
}

// The header's own macros against the .bin and the manifest: _QS, _ENERGY, _CHECKSUM_HI
// and _LO, the include guard and the GLSL access macros.
void check_header_macros(const std::string& header, const TableFileClaims& e, const LoadedTable& t,
                         std::vector<std::string>& out) {
  const std::string M = upper_name(e.name);
  auto bad = [&](const std::string& what) { out.push_back(what); };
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

void check_header(const std::string& header, const TableFileClaims& e, const LoadedTable& t,
                  std::vector<std::string>& out) {
  try {
    HeaderFacts h = parse_table_header(header, e.name);
    if (h.n != t.n) out.push_back("N define is " + std::to_string(h.n) + ", .bin has " + std::to_string(t.n));
    if (h.checksum != t.checksum)
      out.push_back("CHECKSUM define is " + hex(h.checksum, 16) + ", .bin has " + hex(t.checksum, 16));
    if (h.xyz.size() != t.xyz.size() || std::memcmp(h.xyz.data(), t.xyz.data(), t.xyz.size() * sizeof(float)) != 0)
      out.push_back("points differ from " + e.name + ".bin");
  } catch (const std::exception& ex) {
    out.push_back(ex.what());
  }
  check_header_macros(header, e, t, out);
}

const TableFileForm kBinForm = {"bin", ".bin", kMaxBinBytes, format_bin, nullptr};
const TableFileForm kHeaderForm = {"header", ".h", kMaxTextBytes, format_table_header, check_header};

// The registry. The .bin comes first: it is the source every other form is checked against.
const TableFileForm* const kForms[] = {&kBinForm, &kHeaderForm, &kHlslForm, &kWgslForm};

}  // namespace

std::span<const TableFileForm> table_file_forms() {
  static const std::vector<TableFileForm> forms = [] {
    std::vector<TableFileForm> v;
    for (const TableFileForm* f : kForms) v.push_back(*f);
    return v;
  }();
  return forms;
}

const TableFileForm* find_table_file_form(const std::string& kind) {
  for (const TableFileForm& f : table_file_forms())
    if (kind == f.kind) return &f;
  return nullptr;
}

std::string upper_name(const std::string& name) {
  std::string s = name;
  for (char& c : s)
    if (c >= 'a' && c <= 'z') c = char(c - 'a' + 'A');
  return s;
}

bool line_value(const std::string& text, const std::string& prefix, std::string* value) {
  size_t at = text.find(prefix);
  if (at == std::string::npos) return false;
  size_t begin = at + prefix.size(), end = text.find('\n', begin);
  *value = text.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
  return true;
}

std::vector<float> parse_point_calls(const std::string& text, const std::string& open) {
  std::vector<float> xyz;
  const std::string key = "\n  " + open;
  const char* end = text.data() + text.size();
  for (size_t at = text.find(key); at != std::string::npos; at = text.find(key, at + 1)) {
    const char* p = text.data() + at + key.size();
    for (int k = 0; k < 3; ++k) {
      float v;
      auto r = std::from_chars(p, end, v);
      const char* q = r.ptr;
      if (r.ec == std::errc() && q != end && *q == 'f') ++q;
      if (r.ec != std::errc() || q == end || *q != (k < 2 ? ',' : ')'))
        throw std::runtime_error("malformed point " + std::to_string(xyz.size() / 3));
      xyz.push_back(v);
      p = q + (k < 2 ? 2 : 1);
    }
  }
  return xyz;
}

void check_points_equal(const std::vector<float>& got, const LoadedTable& bin, std::vector<std::string>& problems) {
  if (got.size() != bin.xyz.size())
    problems.push_back("holds " + std::to_string(got.size() / 3) + " points, the .bin " + std::to_string(bin.n));
  else if (std::memcmp(got.data(), bin.xyz.data(), got.size() * sizeof(float)) != 0)
    problems.push_back("points differ from the .bin");
}

}  // namespace sbn
