#pragma once
// Text point files: one "x y z" line per point. Blank lines and lines starting with '#'
// are ignored.
#include <string>

#include "sets/point_set.h"

namespace sbn {

// Throws std::runtime_error naming the file and line: unreadable file, wrong column count,
// non-finite value, or a vector whose length is off 1 by more than 1e-3. Accepted vectors
// are renormalised.
Points read_point_file(const std::string& path);

// Writes 9 significant digits per coordinate (round-trips float32) to a temporary file in
// the same directory, then renames it over path: a failed write leaves no partial file.
void write_point_file(const std::string& path, const Points& points);

}  // namespace sbn
