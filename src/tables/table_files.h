#pragma once
// The registry of per-table files: every file a table set holds for one table (the .bin and
// the forms derived from it) is one row here. The writer, the manifest's "files" list and
// `sbn-table verify` all walk these rows, so a new form is one source file with its
// TableFileForm, one row in table_files.cpp and one line in tables.cmake (docs/table-format.md).
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "tables/table.h"
#include "tables/table_header.h"
#include "tables/table_loader.h"

namespace sbn {

// What a file's check knows of its table: the manifest's claims and the loaded .bin.
struct TableFileClaims {
  std::string name;  // table name, e.g. "sbn_0256"
  double energy = 0;
  bool progressive = false;
};

struct TableFileForm {
  const char* kind;       // the manifest's "kind" of the file: "bin", "header", "hlsl", "wgsl"
  const char* extension;  // appended to the table name: ".bin", ".h", ...
  size_t max_bytes;       // verify refuses a larger file unread
  // The file's bytes for a validated table. Same inputs, same bytes.
  std::string (*format)(const Table& table, const HeaderOrigin& origin);
  // Appends one line per problem of the file's content against the .bin (without the file
  // name; the caller prefixes it). The SHA-256 is checked by the caller. Null for the .bin
  // itself, which the loader checks.
  void (*check)(const std::string& bytes, const TableFileClaims& claims, const LoadedTable& bin,
                std::vector<std::string>& problems);
};

// Every form, in the order the manifest lists them; the first is the .bin.
std::span<const TableFileForm> table_file_forms();
// The row of a kind, or nullptr if this build does not know it.
const TableFileForm* find_table_file_form(const std::string& kind);

// Largest .bin (kTableMaxN float32 points) and largest text form (a header of 2^20 points is ~50 MB).
inline constexpr size_t kMaxBinBytes = kTableHeaderBytes + size_t(kTableMaxN) * 12;
inline constexpr size_t kMaxTextBytes = size_t(64) << 20;

// Helpers for text forms that list their points as calls "\n  <open>x, y, z)": the floats
// in order (an optional 'f' after each), or a std::runtime_error naming the malformed point.
std::vector<float> parse_point_calls(const std::string& text, const std::string& open);
// One problem line if the points differ from the .bin's bit for bit (or in count).
void check_points_equal(const std::vector<float>& got, const LoadedTable& bin, std::vector<std::string>& problems);
// The value after "<prefix>" up to the end of its line, if the text has such a line.
bool line_value(const std::string& text, const std::string& prefix, std::string* value);

// "SBN_0256" from "sbn_0256": the prefix of every macro and constant of a table.
std::string upper_name(const std::string& name);

}  // namespace sbn
