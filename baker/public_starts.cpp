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

namespace {

std::optional<PublicStart> read_start(const std::string& dir, uint32_t n, const char* file_format,
                                      const char* name_format, const char* settings_key) {
  char file[64];
  std::snprintf(file, sizeof file, file_format, n);
  const std::string path = dir + "/" + file;
  if (!std::filesystem::exists(path)) return std::nullopt;
  PublicStart s;
  // The point reader first: it refuses a FIFO or device unopened, where reading the bytes
  // for the checksum would block.
  s.points = read_point_file(path);
  std::ifstream in(path, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  if (!in) throw std::runtime_error("cannot read start " + path);
  if (s.points.size() != n)
    throw std::runtime_error("start " + path + " has " + std::to_string(s.points.size()) + " points, not " +
                             std::to_string(n));
  char name[32];
  std::snprintf(name, sizeof name, name_format, n);
  s.name = name;
  s.file = file;
  s.sha256 = sha256_hex(bytes.str());
  s.settings_key = settings_key;
  return s;
}

}  // namespace

std::optional<PublicStart> find_public_start(const std::string& dir, uint32_t n) {
  return read_start(dir, n, "womersley_me%05u.txt", "womersley:me%05u", "published_start");
}

std::optional<PublicStart> find_searched_start(const std::string& dir, uint32_t n) {
  return read_start(dir, n, "search_%05u.txt", "search:%05u", "searched_start");
}

std::vector<PublicStart> find_starts(const std::string& dir, uint32_t n) {
  std::vector<PublicStart> found;
  if (auto p = find_public_start(dir, n)) found.push_back(std::move(*p));
  if (auto s = find_searched_start(dir, n)) found.push_back(std::move(*s));
  return found;
}

}  // namespace sbn
