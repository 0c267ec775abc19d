// Images: SSIM against an independent implementation and a closed form, RMSE, the tone
// mapping, OpenEXR round trips and bad files, the procedural sky.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>
#include <cstdint>
#include <glm/geometric.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "render/image.h"
#include "render/render_fixtures.h"
#include "render/sky.h"
#include "render/ssim.h"

namespace sbn::render::test {
namespace {

// Straight from the paper's definition: for every 11x11 window fully inside the image,
// Gaussian-weighted (sigma 1.5, 2-D weights normalised to sum 1) means, variances and
// covariance, then SSIM = (2 mx my + C1)(2 sxy + C2) / ((mx^2 + my^2 + C1)(sx^2 + sy^2 + C2)),
// averaged. No separable filtering, no shared code with render/ssim.cpp.
double brute_force_ssim(const std::vector<float>& a, const std::vector<float>& b, int w, int h) {
  double wt[11][11], total = 0.0;
  for (int i = 0; i < 11; ++i)
    for (int j = 0; j < 11; ++j) {
      wt[i][j] = std::exp(-((i - 5) * (i - 5) + (j - 5) * (j - 5)) / (2.0 * 1.5 * 1.5));
      total += wt[i][j];
    }
  const double c1 = 0.0001, c2 = 0.0009;
  double sum = 0.0;
  int count = 0;
  for (int y = 0; y + 11 <= h; ++y)
    for (int x = 0; x + 11 <= w; ++x) {
      double mx = 0, my = 0;
      for (int i = 0; i < 11; ++i)
        for (int j = 0; j < 11; ++j) {
          double q = wt[i][j] / total;
          mx += q * a[(y + i) * w + x + j];
          my += q * b[(y + i) * w + x + j];
        }
      double vx = 0, vy = 0, cxy = 0;
      for (int i = 0; i < 11; ++i)
        for (int j = 0; j < 11; ++j) {
          double q = wt[i][j] / total, dx = a[(y + i) * w + x + j] - mx, dy = b[(y + i) * w + x + j] - my;
          vx += q * dx * dx;
          vy += q * dy * dy;
          cxy += q * dx * dy;
        }
      sum += (2 * mx * my + c1) * (2 * cxy + c2) / ((mx * mx + my * my + c1) * (vx + vy + c2));
      ++count;
    }
  return sum / count;
}

// A deterministic test image with edges, gradients and texture, values in [0, 1].
std::vector<float> pattern(int w, int h) {
  std::vector<float> v(size_t(w) * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double g = 0.3 + 0.4 * x / w + 0.1 * std::sin(0.7 * x) * std::cos(0.45 * y);
      if ((x / 8 + y / 8) % 2) g += 0.15;
      v[size_t(y) * w + x] = float(std::min(1.0, std::max(0.0, g)));
    }
  return v;
}

uint32_t lcg(uint32_t& s) { return s = s * 1664525u + 1013904223u; }

TEST(Ssim, ImageAgainstItselfIsOne) {
  auto a = pattern(40, 30);
  EXPECT_DOUBLE_EQ(ssim(a, a, 40, 30), 1.0);
  Image img(40, 30);
  for (size_t i = 0; i < img.data.size(); ++i) img.data[i] = 2.0f * a[i / 3] + 0.1f * float(i % 3);
  Comparison c = compare(img, img, 1.0f);
  EXPECT_DOUBLE_EQ(c.ssim, 1.0);
  EXPECT_EQ(c.rmse, 0.0);
}

// B = A + c on a constant image: the variances and covariance vanish, so
// SSIM = (2 a (a + c) + C1) / (a^2 + (a + c)^2 + C1) exactly.
TEST(Ssim, ConstantOffsetMatchesClosedForm) {
  const float a0 = 0.4f, c = 0.1f;
  std::vector<float> a(32 * 24, a0), b(32 * 24, a0 + c);
  const double x = a0, y = double(a0 + c), c1 = 1e-4;
  const double want = (2 * x * y + c1) / (x * x + y * y + c1);
  EXPECT_NEAR(ssim(a, b, 32, 24), want, 1e-12);
  EXPECT_NEAR(want, 0.9756157034869544, 1e-7);  // 0.4 against 0.5, worked out by hand
}

TEST(Ssim, RandomPerturbationMatchesBruteForce) {
  const int w = 37, h = 29;
  auto a = pattern(w, h);
  std::vector<float> b = a;
  uint32_t s = 7;
  for (float& v : b) v = std::min(1.0f, std::max(0.0f, v + (float(lcg(s) >> 8) / 16777216.0f - 0.5f) * 0.3f));
  double got = ssim(a, b, w, h), want = brute_force_ssim(a, b, w, h);
  EXPECT_NEAR(got, want, 1e-12);
  EXPECT_LT(got, 0.9);
  EXPECT_GT(got, 0.2);
}

// compare() = tone map (x/(1+x), sRGB) -> Rec.709 luma -> SSIM; here redone independently.
TEST(Ssim, CompareUsesToneMappedLuma) {
  const int w = 24, h = 20;
  Image a(w, h), b(w, h);
  uint32_t s = 3;
  for (size_t i = 0; i < a.data.size(); ++i) {
    a.data[i] = 4.0f * float(lcg(s) >> 8) / 16777216.0f;
    b.data[i] = a.data[i] * (0.8f + 0.4f * float(lcg(s) >> 8) / 16777216.0f);
  }
  auto display = [](float v) {
    double x = v * 1.5 / (1.0 + v * 1.5);
    return x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1 / 2.4) - 0.055;
  };
  auto luma = [&](const Image& im) {
    std::vector<float> y(size_t(w) * h);
    for (size_t i = 0; i < y.size(); ++i)
      y[i] = float(0.2126 * display(im.data[3 * i]) + 0.7152 * display(im.data[3 * i + 1]) +
                   0.0722 * display(im.data[3 * i + 2]));
    return y;
  };
  Comparison c = compare(a, b, 1.5f);
  EXPECT_NEAR(c.ssim, brute_force_ssim(luma(a), luma(b), w, h), 1e-6);  // float tone mapping
  double se = 0.0;
  for (size_t i = 0; i < a.data.size(); ++i) se += (double(a.data[i]) - b.data[i]) * (double(a.data[i]) - b.data[i]);
  EXPECT_NEAR(c.rmse, std::sqrt(se / double(a.data.size())), 1e-12);
}

TEST(Ssim, RejectsMismatchedOrTinyImages) {
  std::vector<float> a(20 * 20, 0.5f), b(20 * 21, 0.5f), tiny(10 * 10, 0.5f);
  EXPECT_THROW(ssim(a, b, 20, 20), std::invalid_argument);
  EXPECT_THROW(ssim(tiny, tiny, 10, 10), std::invalid_argument);
}

TEST(ToneMap, ReinhardThenSrgb) {
  EXPECT_EQ(tone_map(0.0f, 1.0f), 0.0f);
  EXPECT_NEAR(tone_map(1.0f, 1.0f), 1.055 * std::pow(0.5, 1 / 2.4) - 0.055, 1e-6);
  EXPECT_NEAR(tone_map(0.5f, 2.0f), tone_map(1.0f, 1.0f), 1e-7);
  EXPECT_LT(tone_map(1e6f, 1.0f), 1.0f + 1e-6f);
  EXPECT_EQ(tone_map(-1.0f, 1.0f), 0.0f);
}

TEST(Exr, FloatRoundTripIsExact) {
  Scratch dir;
  Image img(7, 5);
  for (size_t i = 0; i < img.data.size(); ++i) img.data[i] = float(i) * 0.37f - 3.0f + 1e-7f * float(i);
  write_exr(img, dir / "a.exr");
  Image back = read_exr(dir / "a.exr");
  ASSERT_EQ(back.width, 7u);
  ASSERT_EQ(back.height, 5u);
  EXPECT_EQ(back.data, img.data);
}

TEST(Exr, HalfRoundTripWithinHalfPrecision) {
  Scratch dir;
  Image img(9, 4);
  for (size_t i = 0; i < img.data.size(); ++i) img.data[i] = 0.01f + float(i) * 1.7f;
  write_exr(img, dir / "h.exr", true);
  Image back = read_exr(dir / "h.exr");
  for (size_t i = 0; i < img.data.size(); ++i) EXPECT_NEAR(back.data[i], img.data[i], img.data[i] * 1e-3);
}

void expect_one_line_error(const std::string& path, const std::string& part) {
  try {
    read_exr(path);
    ADD_FAILURE() << path << " was read";
  } catch (const std::runtime_error& e) {
    std::string m = e.what();
    EXPECT_NE(m.find(part), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    EXPECT_EQ(m.rfind(path, 0), 0u) << m;
  }
}

TEST(Exr, BadFilesGiveOneLineErrors) {
  Scratch dir;
  expect_one_line_error(dir / "missing.exr", "cannot open file");
  write_bytes(dir / "text.exr", "this is not an image\n");
  expect_one_line_error(dir / "text.exr", "not an OpenEXR file");
  Image img(64, 32);
  write_exr(img, dir / "good.exr");
  write_bytes(dir / "cut.exr", read_bytes(dir / "good.exr").substr(0, 60));
  expect_one_line_error(dir / "cut.exr", "cannot read OpenEXR file");
  Image nan(4, 4);
  nan.data[5] = std::nanf("");
  write_exr(nan, dir / "nan.exr");
  expect_one_line_error(dir / "nan.exr", "not finite");
}

TEST(Exr, DeclaredSizeAboveTheLimitIsRefusedBeforeAllocating) {
  Scratch dir;
  write_exr(Image(64, 32), dir / "a.exr");
  try {
    read_exr(dir / "a.exr", 64 * 32 - 1);
    ADD_FAILURE() << "read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("declares 64 x 32 pixels, more than the limit of 2047"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(read_exr(dir / "a.exr", 64 * 32).width, 64u);
  ASSERT_EQ(::mkfifo((dir / "f.exr").c_str(), 0600), 0);
  expect_one_line_error(dir / "f.exr", "not a regular file");  // used to wait forever
}

TEST(Exr, EnvironmentMustHaveFiniteNonNegativeRadiance) {
  Image env(4, 2);
  EXPECT_EQ(environment_problem(env), "");
  env.at(1, 1, 2) = -0.5f;
  EXPECT_NE(environment_problem(env).find("texel (1, 1) has radiance -0.5"), std::string::npos);
  env.at(1, 1, 2) = 3e38f;
  EXPECT_NE(environment_problem(env).find("an environment needs 0 to 1e30"), std::string::npos);
}

TEST(Sky, DiscDeliversTheRequestedIrradiance) {
  SkyParams p;
  p.width = 128;
  p.height = 64;
  p.sun_irradiance = 5.0;
  Image with = procedural_sky(p);
  p.sun_irradiance = 0.0;
  Image without = procedural_sky(p);
  p.sun_irradiance = 5.0;
  const glm::dvec3 sun = sun_direction(p);
  double e = 0.0;
  const double pi = std::numbers::pi;
  for (uint32_t y = 0; y < p.height; ++y)
    for (uint32_t x = 0; x < p.width; ++x) {
      glm::dvec3 d = equirect_direction((x + 0.5) / p.width, (y + 0.5) / p.height);
      double dw = (2 * pi / p.width) * (pi / p.height) * std::sin(pi * (y + 0.5) / p.height);
      // The disc's colour is (1, 0.93, 0.82); its red channel carries the normalisation.
      e += (with.at(x, y, 0) - without.at(x, y, 0)) * std::max(0.0, glm::dot(d, sun)) * dw;
    }
  EXPECT_NEAR(e, 5.0, 5.0 * 1e-5);
  EXPECT_EQ(procedural_sky(p).data, with.data);  // deterministic
}

TEST(Sky, ConventionRoundTrips) {
  for (double u : {0.0, 0.1, 0.25, 0.6, 0.99})
    for (double v : {0.05, 0.3, 0.5, 0.9}) {
      double u2, v2;
      equirect_uv(equirect_direction(u, v), &u2, &v2);
      EXPECT_NEAR(u2, u, 1e-12);
      EXPECT_NEAR(v2, v, 1e-12);
    }
  glm::dvec3 d = equirect_direction(0.25, 0.5);
  EXPECT_NEAR(d.x, 1.0, 1e-12);  // u = 0.25 looks along +x
  EXPECT_NEAR(equirect_direction(0.0, 0.5).z, -1.0, 1e-12);
}

}  // namespace
}  // namespace sbn::render::test
