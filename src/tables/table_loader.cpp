#include "table_loader.h"

#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>

namespace sbn {

namespace {

// Fields are decoded byte by byte, so the loader also works on a big-endian host.
uint32_t u32_at(const uint8_t* p) {
  return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}
uint64_t u64_at(const uint8_t* p) { return uint64_t(u32_at(p)) | uint64_t(u32_at(p + 4)) << 32; }
double f64_at(const uint8_t* p) {
  uint64_t u = u64_at(p);
  double d;
  std::memcpy(&d, &u, 8);
  return d;
}
float f32_at(const uint8_t* p) {
  uint32_t u = u32_at(p);
  float f;
  std::memcpy(&f, &u, 4);
  return f;
}

std::string hex32(uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%08x", static_cast<unsigned>(v));
  return buf;
}
std::string hex64(uint64_t v) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "0x%016llx", static_cast<unsigned long long>(v));
  return buf;
}

TableLoad fail(TableError error, std::string message) {
  TableLoad r;
  r.error = error;
  r.message = std::move(message);
  return r;
}

std::string bytes_text(size_t n) { return std::to_string(n) + (n == 1 ? " byte" : " bytes"); }

}  // namespace

size_t bytes_per_point(uint32_t encoding) {
  switch (encoding) {
    case uint32_t(Encoding::Float32): return 12;
    case uint32_t(Encoding::Oct32): return 4;
  }
  return 0;
}

const char* table_error_name(TableError error) {
  switch (error) {
    case TableError::None: return "ok";
    case TableError::CannotOpen: return "cannot-open";
    case TableError::Truncated: return "truncated";
    case TableError::BadMagic: return "bad-magic";
    case TableError::BadEndianness: return "bad-endianness";
    case TableError::UnsupportedVersion: return "unsupported-version";
    case TableError::HeaderChecksumMismatch: return "header-checksum-mismatch";
    case TableError::UnsupportedEncoding: return "unsupported-encoding";
    case TableError::BadReserved: return "bad-reserved";
    case TableError::BadCount: return "bad-count";
    case TableError::SizeMismatch: return "size-mismatch";
    case TableError::TrailingBytes: return "trailing-bytes";
    case TableError::ChecksumMismatch: return "checksum-mismatch";
    case TableError::NotUnitVector: return "not-unit-vector";
    case TableError::BadQs: return "bad-qs";
  }
  return "unknown";
}

uint64_t fnv1a64(const void* data, size_t size) {
  const uint8_t* p = static_cast<const uint8_t*>(data);
  uint64_t h = 0xcbf29ce484222325ull;
  for (size_t i = 0; i < size; ++i) h = (h ^ p[i]) * 0x100000001b3ull;
  return h;
}

void decode_oct32(uint32_t code, double out[3]) {
  // int16 snorm; -32768 is clamped like a GPU snorm unpack does.
  double x = std::fmax(double(int16_t(uint16_t(code & 0xffffu))) / 32767.0, -1.0);
  double y = std::fmax(double(int16_t(uint16_t(code >> 16))) / 32767.0, -1.0);
  double z = 1.0 - std::fabs(x) - std::fabs(y);
  if (z < 0.0) {  // lower hemisphere is folded over the diagonals
    double fx = (1.0 - std::fabs(y)) * (x >= 0.0 ? 1.0 : -1.0);
    double fy = (1.0 - std::fabs(x)) * (y >= 0.0 ? 1.0 : -1.0);
    x = fx;
    y = fy;
  }
  double len = std::sqrt(x * x + y * y + z * z);
  out[0] = x / len;
  out[1] = y / len;
  out[2] = z / len;
}

void decode_oct32(uint32_t code, float out[3]) {
  double d[3];
  decode_oct32(code, d);
  for (int k = 0; k < 3; ++k) out[k] = float(d[k]);
}

TableLoad parse_table(const void* data, size_t size) {
  const uint8_t* p = static_cast<const uint8_t*>(data);
  if (size < 4)
    return fail(TableError::Truncated, "truncated: file has " + bytes_text(size) + ", too short for the magic");
  if (std::memcmp(p, kTableMagic, 4) != 0)
    return fail(TableError::BadMagic, "bad magic: not an sbn table (expected \"SBNT\")");
  if (size < 12) return fail(TableError::Truncated, "truncated: file has " + bytes_text(size) + ", header needs 56");
  uint32_t marker = u32_at(p + 8);
  if (marker != kTableEndianMarker)
    return fail(TableError::BadEndianness, marker == 0x04030201u ? "bad endianness: file is big-endian"
                                                                 : "bad endianness marker " + hex32(marker));
  uint32_t version = u32_at(p + 4);
  if (version != kTableVersion)
    return fail(TableError::UnsupportedVersion,
                "unsupported version " + std::to_string(version) + " (this loader reads version 1)");
  if (size < kTableHeaderBytes)
    return fail(TableError::Truncated, "truncated: file has " + bytes_text(size) + ", header needs 56");
  uint64_t header_sum = fnv1a64(p, 48), stored_header_sum = u64_at(p + 48);
  if (header_sum != stored_header_sum)
    return fail(TableError::HeaderChecksumMismatch,
                "header checksum mismatch: stored " + hex64(stored_header_sum) + ", computed " + hex64(header_sum));
  uint32_t encoding = u32_at(p + 12), n = u32_at(p + 16), flags = u32_at(p + 20);
  size_t per_point = bytes_per_point(encoding);
  if (per_point == 0) return fail(TableError::UnsupportedEncoding, "unsupported encoding " + std::to_string(encoding));
  if ((flags & ~kTableKnownFlags) != 0)
    return fail(TableError::BadReserved, "flags field is " + hex32(flags) +
                                             ": unknown bits (known: " + hex32(kTableKnownFlags) + ", progressive)");
  if (n == 0 || n > kTableMaxN)
    return fail(TableError::BadCount, "N = " + std::to_string(n) + " is out of range 1.." + std::to_string(kTableMaxN));
  double qs = f64_at(p + 24);
  if (!(qs >= 0.0 && qs <= 1.7976931348623157e308)) {  // false for NaN, inf and negatives
    char buf[48];
    std::snprintf(buf, sizeof buf, "%g", qs);
    return fail(TableError::BadQs, std::string("qs is ") + buf + ", not a finite non-negative number");
  }
  uint64_t payload_bytes = u64_at(p + 32);
  if (payload_bytes != uint64_t(n) * per_point)
    return fail(TableError::SizeMismatch, "size mismatch: payload is " + std::to_string(payload_bytes) +
                                              " bytes, N = " + std::to_string(n) + " needs " +
                                              std::to_string(uint64_t(n) * per_point));
  size_t expected = kTableHeaderBytes + size_t(payload_bytes);
  if (size < expected)
    return fail(TableError::Truncated,
                "truncated: file has " + bytes_text(size) + ", header says " + std::to_string(expected));
  if (size > expected)
    return fail(TableError::TrailingBytes,
                "trailing bytes: file has " + bytes_text(size) + ", header says " + std::to_string(expected));
  const uint8_t* payload = p + kTableHeaderBytes;
  uint64_t sum = fnv1a64(payload, size_t(payload_bytes)), stored_sum = u64_at(p + 40);
  if (sum != stored_sum)
    return fail(TableError::ChecksumMismatch,
                "checksum mismatch: stored " + hex64(stored_sum) + ", computed " + hex64(sum));

  TableLoad r;
  LoadedTable& t = r.table;
  t.n = n;
  t.qs = qs;
  t.flags = flags;
  t.encoding = Encoding(encoding);
  t.checksum = sum;
  t.payload.assign(payload, payload + payload_bytes);
  t.xyz.resize(size_t(n) * 3);
  for (uint32_t i = 0; i < n; ++i) {
    float* v = &t.xyz[size_t(i) * 3];
    if (t.encoding == Encoding::Float32) {
      for (int k = 0; k < 3; ++k) v[k] = f32_at(payload + size_t(i) * 12 + k * 4);
    } else {
      decode_oct32(u32_at(payload + size_t(i) * 4), v);
    }
    double len = std::sqrt(double(v[0]) * v[0] + double(v[1]) * v[1] + double(v[2]) * v[2]);
    if (!(std::fabs(len - 1.0) <= kTableUnitTolerance)) {  // also catches NaN and inf
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.9g", len);
      return fail(TableError::NotUnitVector,
                  "point " + std::to_string(i) + " is not a unit vector (length " + buf + ")");
    }
  }
  return r;
}

TableLoad load_table(const std::string& path) {
  struct stat st;  // a FIFO or device would block the read or never end: refused unopened
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) return fail(TableError::CannotOpen, "not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) return fail(TableError::CannotOpen, "cannot open file");
  // Chunked read() (not istreambuf_iterator, which throws on a directory), stopping one
  // byte past the largest possible table so a huge file is not read whole.
  const size_t limit = kTableHeaderBytes + size_t(kTableMaxN) * 12 + 1;
  std::vector<char> bytes;
  while (in && bytes.size() < limit) {
    size_t at = bytes.size();
    bytes.resize(std::min(limit, at + (size_t(1) << 16)));
    in.read(bytes.data() + at, std::streamsize(bytes.size() - at));
    bytes.resize(at + size_t(in.gcount()));
  }
  if (in.bad()) return fail(TableError::CannotOpen, "cannot read file (a directory?)");
  if (bytes.size() >= limit) {
    TableLoad r = parse_table(bytes.data(), kTableHeaderBytes);
    if (r.error == TableError::BadMagic) return r;
    return fail(TableError::TrailingBytes, "file is larger than any table (" + std::to_string(limit - 1) + " bytes)");
  }
  return parse_table(bytes.data(), bytes.size());
}

}  // namespace sbn
