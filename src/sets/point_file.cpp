#include "sets/point_file.h"

#include <sys/stat.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "util/atomic_file.h"

namespace sbn {

Points read_point_file(const std::string& path) {
  struct stat st;  // a FIFO or device would block the read or never end: refused unopened
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
    throw std::runtime_error("cannot read point file '" + path + "': not a regular file");
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read point file '" + path + "'");
  Points points;
  std::string line;
  for (int lineno = 1; std::getline(in, line); ++lineno) {
    size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream fields(line);
    std::vector<double> v;
    std::string tok;
    auto where = [&] { return path + ":" + std::to_string(lineno) + ": "; };
    while (fields >> tok) {
      char* end = nullptr;
      double x = std::strtod(tok.c_str(), &end);
      if (end == tok.c_str() || *end != '\0') throw std::runtime_error(where() + "'" + tok + "' is not a number");
      if (!std::isfinite(x)) throw std::runtime_error(where() + "non-finite value '" + tok + "'");
      v.push_back(x);
    }
    if (v.size() != 3)
      throw std::runtime_error(where() + "expected 3 columns (x y z), found " + std::to_string(v.size()));
    glm::dvec3 p(v[0], v[1], v[2]);
    double len = std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
    if (std::fabs(len - 1.0) > 1e-3)
      throw std::runtime_error(where() + "not a unit vector (length " + std::to_string(len) + ")");
    points.push_back(p / len);
  }
  if (points.empty()) throw std::runtime_error("point file '" + path + "' holds no points");
  return points;
}

void write_point_file(const std::string& path, const Points& points) {
  std::string text;
  text.reserve(points.size() * 48);
  char buf[96];
  for (const auto& p : points) {
    std::snprintf(buf, sizeof buf, "%.9g %.9g %.9g\n", float(p.x), float(p.y), float(p.z));
    text += buf;
  }
  write_file_atomically(path, text);
}

}  // namespace sbn
