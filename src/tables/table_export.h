#pragma once
// A loaded table in formats other ecosystems read directly (sbn-table export).
#include <string>

#include "tables/table_loader.h"

namespace sbn {

enum class ExportFormat { Csv, Json, Npy };

// Parses "csv", "json" or "npy"; throws std::invalid_argument naming the choices.
ExportFormat parse_export_format(const std::string& text);

// The file's bytes; the points are the loader's decoded floats (xyz).
// csv:  "x,y,z" header line, then one point per line, 9 significant digits (round-trips float32).
// json: {"n": N, "qs": .., "encoding": "..", "checksum": "0x..", "progressive": true|false,
//        "points": [[x, y, z], ...]} ("progressive": the .bin's flag, docs/progressive.md).
// npy:  NumPy format 1.0, little-endian float32, shape (N, 3), C order (numpy.load reads it).
std::string export_table(const LoadedTable& table, ExportFormat format);

}  // namespace sbn
