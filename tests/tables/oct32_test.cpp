// oct32 precision, measured the way docs/table-format.md reports it.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sets/rng.h"
#include "tables/oct32.h"
#include "tables/table_loader.h"

namespace sbn::test {
namespace {

// Max angle between v and decode(encode(v)) over 2M random unit vectors (uniform on the
// sphere by rejection from the cube, so no trig is involved in drawing them).
TEST(Oct32, MaxAngularErrorOn2MRandomVectors) {
  Rng rng(20240601);
  double max_rad = 0;
  for (int count = 0; count < 2000000;) {
    double x = 2 * rng.uniform() - 1, y = 2 * rng.uniform() - 1, z = 2 * rng.uniform() - 1;
    double len = std::sqrt(x * x + y * y + z * z);
    if (len > 1 || len < 1e-3) continue;
    ++count;
    float v[3] = {float(x / len), float(y / len), float(z / len)}, d[3];
    decode_oct32(encode_oct32(v), d);
    double cx = double(v[1]) * d[2] - double(v[2]) * d[1], cy = double(v[2]) * d[0] - double(v[0]) * d[2],
           cz = double(v[0]) * d[1] - double(v[1]) * d[0];
    double dot = double(v[0]) * d[0] + double(v[1]) * d[1] + double(v[2]) * d[2];
    max_rad = std::fmax(max_rad, std::atan2(std::sqrt(cx * cx + cy * cy + cz * cz), dot));
  }
  double max_deg = max_rad * 180.0 / std::numbers::pi;
  std::printf("oct32 max angular error over 2M random vectors: %.3g deg (%.3g rad)\n", max_deg, max_rad);
  EXPECT_LT(max_deg, 0.0026);  // measured 0.00247; plain rounding gives 0.00369
}

TEST(Oct32, AxesAndDiagonalsAreExactEnough) {
  const float cases[][3] = {{1, 0, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, {0.6f, 0, -0.8f}};
  for (const auto& v : cases) {
    float d[3];
    decode_oct32(encode_oct32(v), d);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(d[k], v[k], 1e-4) << k;
  }
}

}  // namespace
}  // namespace sbn::test
