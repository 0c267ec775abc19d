#pragma once
// A baked table set: per table the files of tables/table_files.h (<name>.bin, .h, .hlsl,
// .wgsl), sbn_tables.h, and manifest.json describing them (format in docs/table-format.md).
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tables/table.h"

namespace sbn {

// One table of a set and what the manifest records with it.
struct TableSetEntry {
  Table table;
  nlohmann::json tuning = nlohmann::json::object();  // free-form: candidates, iterations, seconds, device
  std::string command;                               // regenerating command; empty = TableSetOptions::command
  std::string kind;                                  // what the points are; empty = TableSetOptions::kind
};

struct TableSetOptions {
  std::string command;       // regenerating command, written into every header and the manifest
  std::string tool_version;  // "<tool> <version>", e.g. "sbn-bake 0.1.0"; headers name the tool
  std::string kind;          // what the points are, e.g. "spherical blue noise" (HeaderOrigin::kind)
};

inline constexpr const char* kManifestName = "manifest.json";
inline constexpr const char* kIndexHeaderName = "sbn_tables.h";

// File name -> bytes of everything write_table_set writes (tables sorted by N, then name).
// Same inputs, same bytes. Throws std::invalid_argument for a bad table, duplicate names,
// or a bad command, tool version or kind.
std::map<std::string, std::string> format_table_set(std::vector<TableSetEntry> tables, const TableSetOptions& options);

// Creates dir if needed and writes format_table_set's files as one transaction
// (util/file_set_commit.h): changed files are staged inside dir, fsync'ed, committed by a
// journal and renamed into place (the manifest last); a kill or a full disk before the
// commit point leaves the old set, after it the new set (the next write finishes the
// renames; verify_manifest and read_manifest see the new set at once). Takes dir's
// DirectoryLock (re-entrant) for the write, on dir as the kernel resolves it (symlinks
// included). Nothing else in dir is touched: earlier tables no longer listed, a README,
// files others write into dir meanwhile all stay as they are. Throws std::runtime_error
// naming the file and the cause; before the commit point the old set is then intact.
void write_table_set(const std::string& dir, std::vector<TableSetEntry> tables, const TableSetOptions& options);

// One file of a table: {"file", "kind", "sha256"} in the entry's "files" list.
struct ManifestFile {
  std::string file, kind, sha256;
};

struct ManifestEntry {
  std::string name, law, encoding, command, tool_version;
  std::string kind;  // what the points are ("spherical blue noise"); empty in manifests before "kind"
  uint32_t n = 0;
  double qs = 0, energy = 0, energy_ratio = 0;
  uint64_t checksum = 0;            // FNV-1a 64 of the .bin payload
  bool progressive = false;         // "progressive": true; absent means false
  std::vector<ManifestFile> files;  // in the order of table_file_forms(); the "bin" one is always there
  std::string bin;                  // the "bin" file's name (the source of every other file)
  nlohmann::json tuning;
  // The listed file of this kind, or nullptr.
  const ManifestFile* file(const std::string& kind) const;
};

struct Manifest {
  std::string command, tool_version, index_header, index_sha256;
  std::string kind;  // of the index header; empty in manifests before "kind"
  std::vector<ManifestEntry> tables;
};

// Throws std::runtime_error naming the file and the missing or malformed field. Strict:
// wrong JSON types, fractions or out-of-range counts, non-finite numbers, repeated keys and
// a format_version other than the integer 1 are errors. Entries written before the "files"
// list (a "bin" and a "header" field) are read as a list of those two.
Manifest read_manifest(const std::string& path);

// Checks a directory against its manifest: every listed file exists with the listed SHA-256;
// each .bin passes the loader with the listed N, qs and checksum; every other listed file
// passes its form's check (table_files.h: for the header its N and CHECKSUM, CHECKSUM_HI/_LO,
// QS and ENERGY defines, include guard and GLSL access macros; for every text form its
// floats equal the .bin's bit for bit). A kind this build does not know is a problem. Only
// regular files are read, each up to a size cap (a FIFO or /dev/zero is refused, not read),
// all through one open directory. Returns one line per problem ("sbn_0256.bin: ..."); empty
// means everything matches.
std::vector<std::string> verify_manifest(const std::string& manifest_path);

// The same checks for one table of dir's manifest (the index header aside).
std::vector<std::string> verify_table_entry(const std::string& dir, const ManifestEntry& entry);

// The table set a manifest describes, rebuilt from its .bin files and recorded settings
// (N, qs, energy, law, name, progressive flag, tuning, command, kind), ready for
// format_table_set / write_table_set: every derived file is then written anew without
// re-running the simulation. The .bin files must pass verification (their listed SHA-256
// and the loader); the derived files may be stale or missing. Throws std::runtime_error.
struct ManifestTableSet {
  std::vector<TableSetEntry> tables;
  TableSetOptions options;
};
ManifestTableSet table_set_from_bins(const std::string& dir);

// For re-run skipping: dir/manifest.json exists and verify_manifest finds nothing wrong.
// (Whether the listed tables are the ones wanted is the caller's check, via read_manifest.)
bool table_set_is_current(const std::string& dir);

}  // namespace sbn
