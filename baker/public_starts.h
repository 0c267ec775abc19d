#pragma once
// Low-energy point sets the bake may start from (baker/starts/, baker/starts/README.md):
// R. Womersley's minimal Riesz s=1 energy sets as published, and the lowest minimum a longer
// search outside the bake found where that is below what the bake's own search reaches. Each
// is one more candidate of its size, descended again. The file's checksum is part of the
// size's settings: a changed or removed file re-bakes the size.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sets/point_set.h"

namespace sbn {

struct PublicStart {
  std::string name;          // "womersley:me01024" or "search:00512"
  std::string file;          // the file name inside the starts directory
  std::string sha256;        // of the file's bytes
  std::string settings_key;  // where the size's settings record it: "published_start" or "searched_start"
  Points points;             // as in the file (renormalised), in the file's order
};

// The directory the bake reads by default: the source tree's baker/starts.
std::string default_public_starts_dir();

// The published set of size n in dir (womersley_meNNNNN.txt), if dir has one. Throws
// std::runtime_error for a file that is there but unreadable or of the wrong size (a damaged
// input is an error, not "no start").
std::optional<PublicStart> find_public_start(const std::string& dir, uint32_t n);

// The searched minimum of size n in dir (search_NNNNN.txt), if dir has one; errors as above.
std::optional<PublicStart> find_searched_start(const std::string& dir, uint32_t n);

// Every start of size n in dir: the published set first, then the searched minimum.
std::vector<PublicStart> find_starts(const std::string& dir, uint32_t n);

}  // namespace sbn
