#pragma once
// The table model: one baked point set and the facts stored with it.
#include <cstdint>
#include <string>
#include <vector>

#include "tables/table_loader.h"

namespace sbn {

struct Table {
  uint32_t n = 0;
  double qs = 0.0;      // charge the simulation ran with
  double energy = 0.0;  // eq. 4 energy of the stored points
  std::string law;      // force law name, e.g. "inverse-square"
  Encoding encoding = Encoding::Float32;
  std::vector<float> xyz;    // 3n floats, unit vectors
  std::string name;          // file stem and symbol prefix; empty = table_name("sbn", n)
                             // or, progressive, table_name("sbn_progressive", n)
  bool progressive = false;  // every prefix is a good set of its own size (docs/progressive.md)
};

// The naming rule of every table file: "<set>_<N>", N zero-padded to 4 digits so file
// listings sort by N up to 9999 ("sbn_0256", "fibonacci_0032"). src/render/render.cmake
// (sbn_table_name) must name the files the same way; tests/render checks that it does.
std::string table_name(const std::string& set, uint32_t n);
std::string table_name(const Table& table);
const char* encoding_name(Encoding encoding);
// Parses "float32" or "oct32"; throws std::invalid_argument.
Encoding parse_encoding(const std::string& text);

// Throws std::invalid_argument naming the problem: N out of 1..kTableMaxN, wrong xyz size,
// a point that is not a finite unit vector, non-finite or negative qs/energy, a name that
// is not [a-z][a-z0-9_]* (no "__", no "gl_" prefix: GLSL reserves both), or a law with
// characters outside printable ASCII.
void validate_table(const Table& table);

// The floats a reader gets back from the .bin: xyz itself for float32, decode(encode(xyz))
// for oct32. Headers print these, so header and .bin always agree.
std::vector<float> stored_points(const Table& table);

}  // namespace sbn
