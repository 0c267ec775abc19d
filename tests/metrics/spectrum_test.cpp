// Angular power spectrum and pair-correlation function on sets with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "metrics/pair_correlation.h"
#include "metrics/spectrum.h"
#include "sets/basic_sets.h"

namespace sbn {
namespace {

TEST(Spectrum, LegendreByHand) {
  EXPECT_EQ(legendre(0, 0.3), 1.0);
  EXPECT_EQ(legendre(1, 0.3), 0.3);
  EXPECT_NEAR(legendre(2, 0.5), -0.125, 1e-16);
  EXPECT_NEAR(legendre(3, 0.5), -0.4375, 1e-16);
  for (uint32_t l = 0; l < 40; ++l) EXPECT_NEAR(legendre(l, 1.0), 1.0, 1e-13);
}

TEST(Spectrum, SinglePointIsFlat) {
  auto s = angular_power_spectrum({glm::normalize(glm::dvec3(1, 2, 3))}, 20);
  ASSERT_EQ(s.size(), 21u);
  for (double v : s) EXPECT_NEAR(v, 1.0, 1e-13);
}

TEST(Spectrum, AntipodalPairsCancelOddDegrees) {
  Points p;
  for (const auto& x : random_points(20, 4)) p.push_back(x), p.push_back(-x);
  auto s = angular_power_spectrum(p, 12);
  EXPECT_NEAR(s[0], 40.0, 1e-12);
  for (uint32_t l = 1; l <= 12; l += 2) EXPECT_NEAR(s[l], 0.0, 1e-12) << l;
  // Even l: twice the spectrum of the 20 directions alone.
  Points dirs;
  for (size_t i = 0; i < p.size(); i += 2) dirs.push_back(p[i]);
  auto d = angular_power_spectrum(dirs, 12);
  for (uint32_t l = 0; l <= 12; l += 2) EXPECT_NEAR(s[l], 2.0 * d[l], 1e-11) << l;
}

TEST(Spectrum, MatchesDirectDoubleSum) {
  Points p = random_points(37, 8);  // not a multiple of the row chunk
  auto s = angular_power_spectrum(p, 9);
  for (uint32_t l = 0; l <= 9; ++l) {
    double sum = 0;
    for (const auto& a : p)
      for (const auto& b : p) sum += legendre(l, glm::dot(a, b));
    EXPECT_NEAR(s[l], sum / p.size(), 1e-11) << l;
  }
}

TEST(Spectrum, RandomIsWhiteFibonacciIsBlue) {
  auto r = angular_power_spectrum(random_points(2000, 2), 32);
  double mean = 0;
  for (uint32_t l = 1; l <= 32; ++l) mean += r[l] / 32;
  EXPECT_NEAR(mean, 1.0, 0.25);
  auto f = angular_power_spectrum(fibonacci_points(2000), 32);
  for (uint32_t l = 1; l <= 32; ++l) EXPECT_LT(f[l], 1e-3) << l;
}

TEST(PairCorrelation, RandomPointsAreUncorrelated) {
  Points p = random_points(3000, 6);
  auto all = pair_correlation(p, 20, std::numbers::pi);
  ASSERT_EQ(all.g.size(), 20u);
  ASSERT_EQ(all.edges.size(), 21u);
  uint64_t total = 0;
  for (size_t k = 0; k < all.g.size(); ++k) {
    EXPECT_NEAR(all.g[k], 1.0, 0.03) << k;
    total += all.pairs[k];
  }
  EXPECT_EQ(total, 3000ull * 2999 / 2);
  auto near = pair_correlation(p, 10, 0.2);
  for (size_t k = 0; k < near.g.size(); ++k) EXPECT_NEAR(near.g[k], 1.0, 0.12) << k;
}

TEST(PairCorrelation, OctahedronByHand) {
  Points o = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  auto pc = pair_correlation(o, 3, std::numbers::pi);  // 12 pairs at pi/2, 3 at pi
  EXPECT_EQ(pc.pairs[0], 0u);
  EXPECT_EQ(pc.pairs[1], 12u);
  EXPECT_EQ(pc.pairs[2], 3u);
  EXPECT_NEAR(pc.g[1], 12.0 / 7.5, 1e-12);  // expected 15 * (cos(pi/3) - cos(2pi/3)) / 2
  EXPECT_NEAR(pc.g[2], 3.0 / 3.75, 1e-12);  // expected 15 * (cos(2pi/3) - cos(pi)) / 2
  EXPECT_THROW(pair_correlation(o, 0, 1.0), std::invalid_argument);
  EXPECT_THROW(pair_correlation(o, 4, 4.0), std::invalid_argument);
}

TEST(PairCorrelation, BlueNoiseHasAnEmptyCore) {
  Points f = fibonacci_points(4096);
  const double spacing = std::sqrt(4 * std::numbers::pi / 4096);
  auto pc = pair_correlation(f, 16, 2 * spacing);
  for (size_t k = 0; k < 4; ++k) EXPECT_EQ(pc.pairs[k], 0u) << k;  // below half the spacing
}

}  // namespace
}  // namespace sbn
