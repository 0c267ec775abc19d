#include "basin_hops.h"

#include <cmath>
#include <glm/geometric.hpp>

#include "sets/rng.h"

namespace sbn {

uint32_t basin_hops(uint32_t n) {
  if (n <= 256) return 40;
  if (n <= 512) return 80;
  if (n <= 1024) return 8;
  if (n <= 2048) return 3;
  return 1;
}

uint32_t hop_chains(uint32_t n) { return n <= 512 ? 4 : 1; }

Points jittered(const Points& points, double sigma_spacings, uint64_t seed) {
  const double pi = 3.14159265358979323846;
  const double sigma = sigma_spacings * std::sqrt(4 * pi / double(points.size()));
  Rng rng(seed);
  double spare = 0;
  bool have_spare = false;
  auto gaussian = [&] {
    if (have_spare) {
      have_spare = false;
      return spare;
    }
    const double u = 1.0 - rng.uniform(), v = rng.uniform();  // u in (0, 1]: log(u) is finite
    const double r = std::sqrt(-2 * std::log(u));
    spare = r * std::sin(2 * pi * v);
    have_spare = true;
    return r * std::cos(2 * pi * v);
  };
  Points out;
  out.reserve(points.size());
  for (const auto& p : points) {
    glm::dvec3 q = p;
    for (int c = 0; c < 3; ++c) q[c] += sigma * gaussian();
    out.push_back(glm::normalize(q));
  }
  return out;
}

}  // namespace sbn
