#include "tables/oct32.h"

#include <cmath>

#include "tables/table_loader.h"

namespace sbn {

namespace {
double sign_of(double v) { return v >= 0.0 ? 1.0 : -1.0; }
int clamp_snorm(double q) { return q < -32767.0 ? -32767 : q > 32767.0 ? 32767 : int(q); }
uint32_t pack(int qx, int qy) { return uint32_t(uint16_t(int16_t(qx))) | uint32_t(uint16_t(int16_t(qy))) << 16; }
}  // namespace

uint32_t encode_oct32(const float v[3]) {
  double x = v[0], y = v[1], z = v[2];
  double s = std::fabs(x) + std::fabs(y) + std::fabs(z);
  double px = x / s, py = y / s;
  if (z < 0.0) {  // fold the lower hemisphere over the diagonals
    double fx = (1.0 - std::fabs(py)) * sign_of(px);
    double fy = (1.0 - std::fabs(px)) * sign_of(py);
    px = fx;
    py = fy;
  }
  double fx = std::floor(px * 32767.0), fy = std::floor(py * 32767.0);
  double len = std::sqrt(x * x + y * y + z * z);
  uint32_t best = 0;
  double best_dot = -2.0;
  // Fixed candidate order, strict improvement only: ties always pick the same code.
  for (int dy = 0; dy < 2; ++dy) {
    for (int dx = 0; dx < 2; ++dx) {
      uint32_t code = pack(clamp_snorm(fx + dx), clamp_snorm(fy + dy));
      double d[3];  // double, not float: float rounding (6e-8) would swamp 1 - cos(1e-4 rad)
      decode_oct32(code, d);
      double dot = (d[0] * x + d[1] * y + d[2] * z) / len;
      if (dot > best_dot) {
        best_dot = dot;
        best = code;
      }
    }
  }
  return best;
}

}  // namespace sbn
