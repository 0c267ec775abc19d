// The reference quadrature (render/reference.h) on the CPU: it keeps the map's energy
// whatever its budget, its sub-texels are the midpoint rule of the bilinear map, and the
// irradiance it gives planes matches a brute-force sum over 8 x 8 sub-texels per texel.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

#include "render/reference.h"
#include "render/sky.h"

namespace sbn::render::test {
namespace {

Image test_sky(double sun_radius) {
  SkyParams p;
  p.width = 64;
  p.height = 32;
  p.sun_radius_deg = sun_radius;
  return procedural_sky(p);
}

glm::dvec3 total(const Quadrature& q) {
  glm::dvec3 t(0.0);
  for (uint32_t k = 0; k < q.size(); ++k) t += glm::dvec3(q.entries[2 * k + 1]);
  return t;
}

double irradiance(const Quadrature& q, const glm::dvec3& n) {
  double e = 0.0;
  for (uint32_t k = 0; k < q.size(); ++k) {
    glm::dvec3 w(q.entries[2 * k]), W(q.entries[2 * k + 1]);
    e += std::max(0.0, glm::dot(n, w)) * (0.2126 * W.x + 0.7152 * W.y + 0.0722 * W.z);
  }
  return e;
}

// Written independently of reference.cpp: every texel split into s x s sub-texels, each the
// bilinear map at its centre times its exact solid angle.
double brute_force_irradiance(const Image& env, const glm::dvec3& n, int s) {
  const int w = int(env.width) * s, h = int(env.height) * s;
  double e = 0.0;
  for (int y = 0; y < h; ++y) {
    double omega =
        (2.0 * std::numbers::pi / w) * (std::cos(std::numbers::pi * y / h) - std::cos(std::numbers::pi * (y + 1) / h));
    for (int x = 0; x < w; ++x) {
      double u = (x + 0.5) / w, v = (y + 0.5) / h;
      glm::dvec3 c = bilinear_env(env, u, v);
      e += std::max(0.0, glm::dot(n, equirect_direction(u, v))) * omega * (0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z);
    }
  }
  return e;
}

TEST(Reference, ConstantMapSumsToTheSphere) {
  Image env(16, 8);
  std::fill(env.data.begin(), env.data.end(), 1.0f);
  for (uint32_t k : {1u, 64u, 100000u}) {
    QuadratureParams p;
    p.directions = k;
    Quadrature q = environment_quadrature(env, p);
    EXPECT_LE(q.size(), k);
    EXPECT_NEAR(total(q).x, 4.0 * std::numbers::pi, 4.0 * std::numbers::pi * 1e-6) << k;
    for (uint32_t i = 0; i < q.size(); ++i) EXPECT_NEAR(glm::length(glm::vec3(q.entries[2 * i])), 1.0f, 1e-6f);
  }
}

TEST(Reference, EnergyIsKeptWhateverTheBudget) {
  Image env = test_sky(12.0);
  QuadratureParams p;
  p.directions = 64 * 32 * 4 / 4;  // s = 2 already gives 4 sub-texels per direction
  Quadrature cells = environment_quadrature(env, p);
  EXPECT_LE(cells.size(), 2048u);
  EXPECT_GE(cells.size(), 2048u - 3u);  // a split adds up to three cells
  p.subsamples = 1;
  p.directions = 1u << 30;  // s raised to 16; every sub-texel is a direction
  Quadrature all = environment_quadrature(env, p);
  EXPECT_EQ(all.size(), 64u * 32u * 256u);
  p.subsamples = 2;
  p.directions = 300;
  Quadrature few = environment_quadrature(env, p);
  EXPECT_LE(few.size(), 300u);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(total(few)[c], total(cells)[c], 1e-6 * total(cells)[c]);  // the same 2 x 2 sub-texels, merged
    EXPECT_NEAR(total(all)[c], total(cells)[c], 3e-4 * total(cells)[c]);  // 16 x 16 against 2 x 2
  }
}

// Planes facing the sun, the zenith, the horizon and the ground: against the brute-force
// 8 x 8 sub-texel sum, every one of 16 x 16 sub-texels (two resolutions of the midpoint
// rule) is within 2e-4 and a 2048-cell budget within 1e-2, for the 12-degree sun and for a
// 1-degree one (about 2 texels of this 64 x 32 map).
TEST(Reference, IrradianceMatchesBruteForce) {
  for (double radius : {12.0, 1.0}) {
    Image env = test_sky(radius);
    SkyParams sp;
    sp.sun_radius_deg = radius;
    QuadratureParams p;
    p.directions = 1u << 30;
    Quadrature all = environment_quadrature(env, p);
    p.directions = 2048;
    Quadrature cells = environment_quadrature(env, p);
    for (glm::dvec3 n : {sun_direction(sp), glm::dvec3(0, 1, 0), glm::dvec3(1, 0, 0), glm::dvec3(0, -1, 0),
                         glm::normalize(glm::dvec3(-1, 0.3, 0.5))}) {
      double want = brute_force_irradiance(env, n, 8);
      EXPECT_NEAR(irradiance(all, n), want, 2e-4 * want) << radius << " " << n.x << "," << n.y << "," << n.z;
      EXPECT_NEAR(irradiance(cells, n), want, 1e-2 * want) << radius << " " << n.x << "," << n.y << "," << n.z;
    }
  }
}

TEST(Reference, RejectsBadParameters) {
  Image env(16, 8);
  EXPECT_THROW(environment_quadrature(Image(), {}), std::invalid_argument);
  EXPECT_THROW(environment_quadrature(env, {0, 2}), std::invalid_argument);
  EXPECT_THROW(environment_quadrature(env, {16, 0}), std::invalid_argument);
  EXPECT_THROW(environment_quadrature(env, {16, 17}), std::invalid_argument);
}

}  // namespace
}  // namespace sbn::render::test
