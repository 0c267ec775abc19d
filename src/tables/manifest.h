#pragma once
// A baked table set: <name>.bin and <name>.h per table, sbn_tables.h, and manifest.json
// describing them (format in docs/table-format.md).
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tables/table.h"

namespace sbn {

struct BakedTable {
  Table table;
  nlohmann::json tuning = nlohmann::json::object();  // free-form: candidates, iterations, seconds, device
  std::string command;                               // regenerating command; empty = BakeOptions::command
};

struct BakeOptions {
  std::string command;       // regenerating command, written into every header and the manifest
  std::string tool_version;  // e.g. "sbn-bake 0.1.0"
};

inline constexpr const char* kManifestName = "manifest.json";
inline constexpr const char* kIndexHeaderName = "sbn_tables.h";

// File name -> bytes of everything write_table_set writes (tables sorted by N, then name).
// Same inputs, same bytes. Throws std::invalid_argument for a bad table, duplicate names,
// or a bad command/tool version.
std::map<std::string, std::string> render_table_set(std::vector<BakedTable> tables, const BakeOptions& options);

// Creates dir if needed and writes render_table_set's files, each to a temporary file then
// renamed over the target, manifest.json last: a manifest never lists files that are not
// complete. Files of earlier bakes that are no longer listed are left alone.
void write_table_set(const std::string& dir, std::vector<BakedTable> tables, const BakeOptions& options);

struct ManifestEntry {
  std::string name, law, encoding, command, tool_version;
  uint32_t n = 0;
  double qs = 0, energy = 0, energy_ratio = 0;
  uint64_t checksum = 0;  // FNV-1a 64 of the .bin payload
  std::string bin, bin_sha256, header, header_sha256;
  nlohmann::json tuning;
};

struct Manifest {
  std::string command, tool_version, index_header, index_sha256;
  std::vector<ManifestEntry> tables;
};

// Throws std::runtime_error naming the file and the missing or malformed field.
Manifest read_manifest(const std::string& path);

// Checks a directory against its manifest: every listed file exists with the listed SHA-256;
// each .bin passes the loader with the listed N, qs and checksum; each header's N and
// CHECKSUM defines match and its floats equal the .bin's bit for bit. Returns one line per
// problem ("sbn_0256.bin: ..."); empty means everything matches.
std::vector<std::string> verify_manifest(const std::string& manifest_path);

// For re-run skipping: dir/manifest.json exists and verify_manifest finds nothing wrong.
// (Whether the listed tables are the ones wanted is the caller's check, via read_manifest.)
bool table_set_is_current(const std::string& dir);

}  // namespace sbn
