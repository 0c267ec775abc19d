#pragma once
// Published low-energy point sets the bake may start from (baker/starts/): R. Womersley's
// minimal Riesz s=1 energy sets. Descended on eq. 4 they reach lower minima than random starts
// at several sizes (docs/best-known.md), so each is one more candidate of its size. The file's
// checksum is part of the size's settings: a changed or removed file re-bakes the size.
#include <cstdint>
#include <optional>
#include <string>

#include "sets/point_set.h"

namespace sbn {

struct PublicStart {
  std::string name;    // "womersley:me01024"
  std::string file;    // the file name inside the starts directory
  std::string sha256;  // of the file's bytes
  Points points;       // as published (renormalised), in the file's order
};

// The directory the bake reads by default: the source tree's baker/starts.
std::string default_public_starts_dir();

// The start of size n in dir, if dir has one. Throws std::runtime_error for a file that is
// there but unreadable or of the wrong size (a damaged input is an error, not "no start").
std::optional<PublicStart> find_public_start(const std::string& dir, uint32_t n);

}  // namespace sbn
