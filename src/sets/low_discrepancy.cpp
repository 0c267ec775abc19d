#include "sets/low_discrepancy.h"

#include <array>
#include <cmath>
#include <numbers>

namespace sbn {
namespace {

constexpr double kTwoPow32Inv = 0x1.0p-32;

// 32-bit direction numbers v_k = m_k << (32 - k), k = 1..32, of the second Sobol dimension.
constexpr std::array<uint32_t, 32> sobol2_directions() {
  std::array<uint32_t, 32> v{};
  uint64_t m = 1;
  for (int k = 1; k <= 32; ++k) {
    v[k - 1] = uint32_t(m << (32 - k));
    m = (m << 1) ^ m;  // m_{k+1} = 2 m_k xor m_k; stays below 2^(k+1)
  }
  return v;
}
constexpr std::array<uint32_t, 32> kSobol2 = sobol2_directions();

template <class Map>
Points lift(uint32_t n, Map uv) {
  Points p(n);
  for (uint32_t i = 0; i < n; ++i) {
    auto [u, v] = uv(i);
    p[i] = square_to_sphere(u, v);
  }
  return p;
}

}  // namespace

double radical_inverse2(uint32_t i) {
  i = (i << 16) | (i >> 16);
  i = ((i & 0x00ff00ffu) << 8) | ((i & 0xff00ff00u) >> 8);
  i = ((i & 0x0f0f0f0fu) << 4) | ((i & 0xf0f0f0f0u) >> 4);
  i = ((i & 0x33333333u) << 2) | ((i & 0xccccccccu) >> 2);
  i = ((i & 0x55555555u) << 1) | ((i & 0xaaaaaaaau) >> 1);
  return double(i) * kTwoPow32Inv;
}

double sobol2(uint32_t i) {
  uint32_t r = 0;
  for (int k = 0; i; i >>= 1, ++k)
    if (i & 1) r ^= kSobol2[k];
  return double(r) * kTwoPow32Inv;
}

double lp_radical_inverse(uint32_t i) {
  uint32_t r = 0;
  for (uint32_t v = 1u << 31; i; i >>= 1, v |= v >> 1)  // column k: the top k+1 bits set
    if (i & 1) r ^= v;
  return double(r) * kTwoPow32Inv;
}

glm::dvec3 square_to_sphere(double u, double v) {
  double z = 1.0 - 2.0 * u;
  double r = 2.0 * std::sqrt(u * (1.0 - u));  // = sqrt(1 - z^2) without cancellation at the poles
  double phi = 2.0 * std::numbers::pi * v;
  return {r * std::cos(phi), r * std::sin(phi), z};
}

Points hammersley_points(uint32_t n) {
  return lift(n, [n](uint32_t i) { return std::pair{double(i) / n, radical_inverse2(i)}; });
}

Points sobol_points(uint32_t n) {
  return lift(n, [](uint32_t i) { return std::pair{radical_inverse2(i), sobol2(i)}; });
}

Points lp_points(uint32_t n) {
  return lift(n, [n](uint32_t i) { return std::pair{double(i) / n, lp_radical_inverse(i)}; });
}

}  // namespace sbn
