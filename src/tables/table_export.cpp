#include "tables/table_export.h"

#include <bit>
#include <cstdio>
#include <stdexcept>

#include "util/hex.h"

namespace sbn {

namespace {

std::string g9(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

std::string csv(const LoadedTable& t) {
  std::string s = "x,y,z\n";
  for (size_t i = 0; i + 2 < t.xyz.size(); i += 3)
    s += g9(t.xyz[i]) + "," + g9(t.xyz[i + 1]) + "," + g9(t.xyz[i + 2]) + "\n";
  return s;
}

std::string json(const LoadedTable& t) {
  char qs[40];
  std::snprintf(qs, sizeof qs, "%.17g", t.qs);  // round-trips the stored double
  std::string s =
      "{\n  \"n\": " + std::to_string(t.n) + ",\n  \"qs\": " + qs + ",\n  \"encoding\": \"" +
      (t.encoding == Encoding::Oct32 ? "oct32" : "float32") + "\",\n  \"checksum\": \"" + hex(t.checksum, 16) +
      "\",\n  \"progressive\": " + (t.flags & kTableFlagProgressive ? "true" : "false") + ",\n  \"points\": [\n";
  for (size_t i = 0; i + 2 < t.xyz.size(); i += 3)
    s += "    [" + g9(t.xyz[i]) + ", " + g9(t.xyz[i + 1]) + ", " + g9(t.xyz[i + 2]) + "]" +
         (i + 3 < t.xyz.size() ? ",\n" : "\n");
  return s + "  ]\n}\n";
}

// https://numpy.org/doc/stable/reference/generated/numpy.lib.format.html, version 1.0:
// magic, version, u16 header length, a Python dict literal padded with spaces to a
// multiple of 64 bytes (ending in '\n'), then the raw data.
std::string npy(const LoadedTable& t) {
  std::string dict = "{'descr': '<f4', 'fortran_order': False, 'shape': (" + std::to_string(t.n) + ", 3), }";
  size_t total = 10 + dict.size() + 1;
  dict.append((64 - total % 64) % 64, ' ');
  dict += '\n';
  std::string s = "\x93NUMPY";
  s += '\x01';
  s += '\x00';
  s += char(dict.size() & 0xff);
  s += char(dict.size() >> 8);
  s += dict;
  // Little-endian float32 whatever the host: the bytes of each float, low byte first.
  for (float f : t.xyz) {
    const uint32_t u = std::bit_cast<uint32_t>(f);
    for (int k = 0; k < 4; ++k) s += char((u >> (8 * k)) & 0xff);
  }
  return s;
}

}  // namespace

ExportFormat parse_export_format(const std::string& text) {
  if (text == "csv") return ExportFormat::Csv;
  if (text == "json") return ExportFormat::Json;
  if (text == "npy") return ExportFormat::Npy;
  throw std::invalid_argument("unknown format '" + text + "' (expected csv, json or npy)");
}

std::string export_table(const LoadedTable& table, ExportFormat format) {
  switch (format) {
    case ExportFormat::Csv: return csv(table);
    case ExportFormat::Json: return json(table);
    case ExportFormat::Npy: return npy(table);
  }
  throw std::invalid_argument("unknown export format");
}

}  // namespace sbn
