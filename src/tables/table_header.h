#pragma once
// Generated headers: one file that is valid C, C++ and GLSL (format in docs/table-format.md).
#include <cstdint>
#include <string>
#include <vector>

#include "tables/table.h"

namespace sbn {

// Default GLSL cut-off: N above it uses the storage-buffer path (shaders may #define
// SBN_CONST_ARRAY_MAX_N before the #include to move it).
inline constexpr uint32_t kConstArrayMaxN = 1024;

// The header of one table (<name>.h). `command` is the regenerating command, written into
// a comment; it must be printable ASCII and must not end in '\' (that would continue the
// comment onto the next line). Throws std::invalid_argument.
std::string format_table_header(const Table& table, const std::string& command);

// sbn_tables.h: includes every table header and, in C/C++, a lookup list by N.
std::string format_index_header(const std::vector<Table>& tables, const std::string& command);

// What a table header states, read back from its text (for verification and tests).
struct HeaderFacts {
  uint32_t n = 0;
  uint64_t checksum = 0;
  std::vector<float> xyz;  // the numbers inside SBN_TABLE_POINT(...), in order
};
// Throws std::runtime_error naming what is missing or malformed.
HeaderFacts parse_table_header(const std::string& text, const std::string& name);

// float with 9 significant digits (like %.9g), which round-trips float32 exactly,
// always with '.' or 'e' so GLSL reads a float literal.
std::string float_literal(float value);
// double as its shortest round-trip decimal, always with '.' or 'e'.
std::string double_literal(double value);

}  // namespace sbn
