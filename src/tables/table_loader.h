#pragma once
// Reader of sbn point tables (.bin, format version 1; layout in docs/table-format.md).
// Self-contained on purpose: this header and table_loader.cpp need only the C++17
// standard library, so a renderer can copy the pair into its own tree.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace sbn {

inline constexpr char kTableMagic[4] = {'S', 'B', 'N', 'T'};
inline constexpr uint32_t kTableVersion = 1;
inline constexpr uint32_t kTableEndianMarker = 0x01020304u;  // stored little-endian: 04 03 02 01
inline constexpr size_t kTableHeaderBytes = 56;
inline constexpr uint32_t kTableMaxN = 1u << 20;
// Bits of the header's flags word (bytes 20..23; it was "reserved, 0" before progressive
// tables, so every older file reads as flags 0).
inline constexpr uint32_t kTableFlagProgressive = 1u;  // every prefix is a good set (docs/progressive.md)
inline constexpr uint32_t kTableKnownFlags = kTableFlagProgressive;
// A stored point whose length is off 1 by more than this is rejected (float32 rounding
// of a unit vector is ~1e-7; oct32 decodes to unit length up to float rounding).
inline constexpr double kTableUnitTolerance = 1e-5;

enum class Encoding : uint32_t {
  Float32 = 0,  // 3 little-endian IEEE float32 per point: x y z (12 bytes)
  Oct32 = 1,    // octahedral map, two int16 snorm in one little-endian uint32 (4 bytes)
};

// Payload bytes per point for a known encoding, 0 otherwise.
size_t bytes_per_point(uint32_t encoding);

enum class TableError {
  None,
  CannotOpen,              // file missing or unreadable
  Truncated,               // shorter than the header, or than header + payload
  BadMagic,                // first 4 bytes are not "SBNT"
  BadEndianness,           // endianness marker is not 04 03 02 01
  UnsupportedVersion,      // version other than kTableVersion
  HeaderChecksumMismatch,  // FNV-1a of header bytes 0..47 differs from the stored one
  UnsupportedEncoding,     // encoding field is not a known Encoding
  BadReserved,             // flags field has bits this loader does not know
  BadCount,                // N is 0 or above kTableMaxN
  SizeMismatch,            // payload byte count is not N * bytes_per_point(encoding)
  TrailingBytes,           // file is longer than header + payload
  ChecksumMismatch,        // FNV-1a of the payload differs from the stored one
  NotUnitVector,           // a point is not finite or not of unit length
  BadQs,                   // qs is NaN, infinite or negative (last: the values above keep their numbers)
};

// Stable lower-case name of an error, e.g. "checksum-mismatch".
const char* table_error_name(TableError error);

struct LoadedTable {
  uint32_t n = 0;
  double qs = 0.0;
  Encoding encoding = Encoding::Float32;
  uint32_t flags = 0;            // kTableFlag* bits
  uint64_t checksum = 0;         // FNV-1a 64 of the payload, as stored and verified
  std::vector<uint8_t> payload;  // stored bytes, exactly what a storage buffer expects
  std::vector<float> xyz;        // 3n floats, decoded
};

struct TableLoad {
  TableError error = TableError::None;
  std::string message;  // empty when ok, else one line saying what is wrong
  LoadedTable table;
  bool ok() const { return error == TableError::None; }
};

// Parses a whole .bin image; never throws for bad data.
TableLoad parse_table(const void* data, size_t size);
// Reads and parses a .bin file; the message is prefixed with nothing (callers add the path).
TableLoad load_table(const std::string& path);

// 64-bit FNV-1a (offset basis 0xcbf29ce484222325, prime 0x100000001b3).
uint64_t fnv1a64(const void* data, size_t size);

// Decodes one oct32 code to a unit vector in double; the float version rounds that once.
void decode_oct32(uint32_t code, double out[3]);
void decode_oct32(uint32_t code, float out[3]);

}  // namespace sbn
