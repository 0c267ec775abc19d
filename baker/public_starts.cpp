#include "public_starts.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "sets/point_file.h"
#include "tables/sha256.h"

namespace sbn {

std::string default_public_starts_dir() { return SBN_PUBLIC_STARTS_DIR; }

std::optional<PublicStart> find_public_start(const std::string& dir, uint32_t n) {
  char file[64];
  std::snprintf(file, sizeof file, "womersley_me%05u.txt", n);
  const std::string path = dir + "/" + file;
  if (!std::filesystem::exists(path)) return std::nullopt;
  PublicStart s;
  // The point reader first: it refuses a FIFO or device unopened, where reading the bytes
  // for the checksum would block.
  s.points = read_point_file(path);
  std::ifstream in(path, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  if (!in) throw std::runtime_error("cannot read public start " + path);
  if (s.points.size() != n)
    throw std::runtime_error("public start " + path + " has " + std::to_string(s.points.size()) + " points, not " +
                             std::to_string(n));
  char name[32];
  std::snprintf(name, sizeof name, "womersley:me%05u", n);
  s.name = name;
  s.file = file;
  s.sha256 = sha256_hex(bytes.str());
  return s;
}

}  // namespace sbn
