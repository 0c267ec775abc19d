#include "sets/healpix.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace sbn {
namespace {

// omz = 1 - z is passed separately so polar rings near z = 1 keep full precision in sin(theta).
void add_ring(Points& p, double z, double omz, uint32_t count, double phi0) {
  double r = std::sqrt(omz * (1.0 + z));
  double dphi = 2.0 * std::numbers::pi / count;
  for (uint32_t j = 0; j < count; ++j) {
    double phi = phi0 + j * dphi;
    p.emplace_back(r * std::cos(phi), r * std::sin(phi), z);
  }
}

}  // namespace

uint32_t healpix_nside(uint32_t n) {
  if (n == 0 || n % 12 != 0) return 0;
  uint32_t q = n / 12, k = uint32_t(std::lround(std::sqrt(double(q))));
  return uint64_t(k) * k == q ? k : 0;
}

std::string healpix_sizes_near(uint32_t n) {
  uint64_t k = uint64_t(std::sqrt(n / 12.0));
  while (12 * k * k > n) --k;
  std::string below = k > 0 ? std::to_string(12 * k * k) + " (Nside " + std::to_string(k) + ")" : "";
  std::string above = std::to_string(12 * (k + 1) * (k + 1)) + " (Nside " + std::to_string(k + 1) + ")";
  return below.empty() ? above : below + " or " + above;
}

Points healpix_points(uint32_t n) {
  const uint32_t k = healpix_nside(n);
  if (k == 0)
    throw std::invalid_argument("healpix needs N = 12*Nside^2 (12, 48, 108, 192, ...); nearest to " +
                                std::to_string(n) + ": " + healpix_sizes_near(n));
  const double k2 = double(k) * k;
  Points p;
  p.reserve(n);
  for (uint32_t i = 1; i < k; ++i) {  // north polar cap
    double omz = double(i) * i / (3.0 * k2);
    add_ring(p, 1.0 - omz, omz, 4 * i, std::numbers::pi / (4.0 * i));
  }
  for (uint32_t i = k; i <= 3 * k; ++i) {  // equatorial belt; odd rings (from Nside) shifted by half a pixel
    double z = (4.0 * k - 2.0 * i) / (3.0 * k);
    double shift = ((i - k) % 2 == 0) ? 1.0 : 0.0;
    add_ring(p, z, 1.0 - z, 4 * k, std::numbers::pi / (4.0 * k) * shift);
  }
  for (uint32_t i = k - 1; i >= 1; --i) {  // south polar cap mirrors the north
    double omz = double(i) * i / (3.0 * k2);
    add_ring(p, -(1.0 - omz), 2.0 - omz, 4 * i, std::numbers::pi / (4.0 * i));
  }
  return p;
}

}  // namespace sbn
