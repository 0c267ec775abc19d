#include "tables/table_bin.h"

#include <bit>

#include "tables/oct32.h"
#include "util/atomic_file.h"

namespace sbn {

namespace {
// Explicit little-endian stores: the bytes do not depend on the host.
void put_u32(std::string& out, uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(char((v >> (8 * i)) & 0xffu));
}
void put_u64(std::string& out, uint64_t v) {
  put_u32(out, uint32_t(v));
  put_u32(out, uint32_t(v >> 32));
}
void put_f32(std::string& out, float f) { put_u32(out, std::bit_cast<uint32_t>(f)); }
void put_f64(std::string& out, double d) { put_u64(out, std::bit_cast<uint64_t>(d)); }

std::string encode_payload(const Table& t) {
  std::string out;
  out.reserve(size_t(t.n) * bytes_per_point(uint32_t(t.encoding)));
  for (size_t i = 0; i + 2 < t.xyz.size(); i += 3) {
    if (t.encoding == Encoding::Oct32) {
      put_u32(out, encode_oct32(&t.xyz[i]));
    } else {
      for (int k = 0; k < 3; ++k) put_f32(out, t.xyz[i + k]);
    }
  }
  return out;
}
}  // namespace

std::string encode_table_bin(const Table& t) {
  validate_table(t);
  std::string payload = encode_payload(t);
  std::string out(kTableMagic, 4);
  put_u32(out, kTableVersion);
  put_u32(out, kTableEndianMarker);
  put_u32(out, uint32_t(t.encoding));
  put_u32(out, t.n);
  put_u32(out, t.progressive ? kTableFlagProgressive : 0u);  // flags
  put_f64(out, t.qs);
  put_u64(out, payload.size());
  put_u64(out, fnv1a64(payload.data(), payload.size()));
  put_u64(out, fnv1a64(out.data(), out.size()));  // header checksum over bytes 0..47
  return out + payload;
}

uint64_t table_checksum(const Table& t) {
  validate_table(t);
  std::string payload = encode_payload(t);
  return fnv1a64(payload.data(), payload.size());
}

void write_table_bin(const std::string& path, const Table& table) {
  write_file_atomically(path, encode_table_bin(table));
}

}  // namespace sbn
