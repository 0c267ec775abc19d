#include "tables/table.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "tables/oct32.h"

namespace sbn {

std::string table_name(const std::string& set, uint32_t n) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "_%04u", n);
  return set + buf;
}

std::string table_name(const Table& table) {
  return table.name.empty() ? table_name(table.progressive ? "sbn_progressive" : "sbn", table.n) : table.name;
}

const char* encoding_name(Encoding encoding) { return encoding == Encoding::Oct32 ? "oct32" : "float32"; }

Encoding parse_encoding(const std::string& text) {
  if (text == "float32") return Encoding::Float32;
  if (text == "oct32") return Encoding::Oct32;
  throw std::invalid_argument("unknown encoding '" + text + "' (expected float32 or oct32)");
}

namespace {
bool valid_name(const std::string& s) {
  if (s.empty() || s[0] < 'a' || s[0] > 'z') return false;
  for (char c : s)
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')) return false;
  return s.find("__") == std::string::npos && s.rfind("gl_", 0) != 0;
}
bool printable(const std::string& s) {
  for (char c : s)
    if (c < 0x20 || c > 0x7e) return false;
  return true;
}
}  // namespace

void validate_table(const Table& t) {
  auto bad = [&](const std::string& what) {
    throw std::invalid_argument("table N = " + std::to_string(t.n) + ": " + what);
  };
  if (t.n == 0 || t.n > kTableMaxN) bad("N is out of range 1.." + std::to_string(kTableMaxN));
  if (t.xyz.size() != size_t(t.n) * 3) bad("xyz has " + std::to_string(t.xyz.size()) + " floats, expected 3N");
  if (!std::isfinite(t.qs) || t.qs < 0) bad("qs is not a finite non-negative number");
  if (!std::isfinite(t.energy) || t.energy < 0) bad("energy is not a finite non-negative number");
  if (t.law.empty() || !printable(t.law)) bad("law must be non-empty printable ASCII");
  if (!valid_name(table_name(t))) bad("name '" + table_name(t) + "' is not [a-z][a-z0-9_]* without '__' or 'gl_'");
  if (t.encoding != Encoding::Float32 && t.encoding != Encoding::Oct32) bad("unknown encoding");
  for (uint32_t i = 0; i < t.n; ++i) {
    const float* v = &t.xyz[size_t(i) * 3];
    double len = std::sqrt(double(v[0]) * v[0] + double(v[1]) * v[1] + double(v[2]) * v[2]);
    if (!(std::fabs(len - 1.0) <= kTableUnitTolerance)) bad("point " + std::to_string(i) + " is not a unit vector");
  }
}

std::vector<float> stored_points(const Table& t) {
  if (t.encoding == Encoding::Float32) return t.xyz;
  std::vector<float> out(t.xyz.size());
  for (size_t i = 0; i + 2 < t.xyz.size(); i += 3) decode_oct32(encode_oct32(&t.xyz[i]), &out[i]);
  return out;
}

}  // namespace sbn
