// Test integrands against a high-order product rule (their stated integrals are right),
// equal-weight convergence, and the rotation statistics.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "metrics/integration.h"
#include "metrics/quality.h"
#include "metrics/rotation.h"
#include "metrics/spectrum.h"
#include "sets/basic_sets.h"

namespace sbn {
namespace {

struct Rule {
  Points x;
  std::vector<double> w;
};

// Gauss-Legendre in z (nodes by Newton on P_n) x equal steps in phi: exact for polynomials
// of degree < min(2 nz, nphi).
Rule product_rule(int nz, int nphi) {
  Rule r;
  for (int i = 0; i < nz; ++i) {
    double z = std::cos(std::numbers::pi * (i + 0.75) / (nz + 0.5)), dp = 0;
    for (int it = 0; it < 100; ++it) {
      double p = legendre(nz, z), q = legendre(nz - 1, z);
      dp = nz * (z * p - q) / (z * z - 1);
      double dz = p / dp;
      z -= dz;
      if (std::fabs(dz) < 1e-16) break;
    }
    dp = nz * (z * legendre(nz, z) - legendre(nz - 1, z)) / (z * z - 1);
    double wz = 2 / ((1 - z * z) * dp * dp);
    for (int j = 0; j < nphi; ++j) {
      double phi = 2 * std::numbers::pi * (j + 0.5) / nphi, s = std::sqrt(1 - z * z);
      r.x.push_back({s * std::cos(phi), s * std::sin(phi), z});
      r.w.push_back(wz * 2 * std::numbers::pi / nphi);
    }
  }
  return r;
}

double apply(const Rule& r, const Integrand& f, const glm::dmat3& rot) {
  double s = 0;
  for (size_t k = 0; k < r.x.size(); ++k) s += r.w[k] * f.f(rot * r.x[k]);
  return s;
}

const Integrand& named(const std::string& name) {
  for (const auto& f : test_integrands())
    if (f.name == name) return f;
  throw std::runtime_error("no integrand " + name);
}

TEST(Integration, RandomRotationsAreRotations) {
  Rng rng(3);
  glm::dvec3 mean(0);
  for (int k = 0; k < 4000; ++k) {
    glm::dmat3 r = random_rotation(rng);
    glm::dmat3 rtr = glm::transpose(r) * r;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) ASSERT_NEAR(rtr[a][b], a == b ? 1.0 : 0.0, 1e-14);
    ASSERT_NEAR(glm::determinant(r), 1.0, 1e-14);
    mean += r * glm::dvec3(0, 0, 1) / 4000.0;
  }
  EXPECT_LT(glm::length(mean), 0.05);  // uniform directions average out
}

TEST(Integration, PolynomialIntegralIsExactUnderAnExactRule) {
  Rule r = product_rule(4, 8);  // degree 6 needs 2 nz > 6 and nphi > 6
  const auto& poly = named("polynomial");
  EXPECT_NEAR(poly.exact, 216 * std::numbers::pi / 35, 1e-15);
  EXPECT_NEAR(apply(r, poly, glm::dmat3(1)), 216 * std::numbers::pi / 35, 1e-13);
  Rng rng(1);
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(apply(r, poly, random_rotation(rng)), 216 * std::numbers::pi / 35, 1e-13);
}

TEST(Integration, EveryStatedIntegralHoldsUnderAFineRule) {
  Rule r = product_rule(300, 600);
  Rng rng(2);
  glm::dmat3 rot = random_rotation(rng);
  for (const auto& f : test_integrands()) {
    if (f.name.rfind("cap_", 0) == 0) continue;  // discontinuous: checked below
    EXPECT_NEAR(apply(r, f, rot), f.exact, 1e-9) << f.name;
  }
  EXPECT_NEAR(apply(r, named("cap_step"), glm::dmat3(1)), 2 * std::numbers::pi, 1e-11);  // nodes symmetric in z
  // Spherical Fibonacci with 4 | N has exactly N/2 points above z = 0 and N/4 above z = 1/2.
  EXPECT_NEAR(integrate(fibonacci_points(1000), named("cap_step"), glm::dmat3(1)), 2 * std::numbers::pi, 1e-13);
  EXPECT_NEAR(integrate(fibonacci_points(1000), named("cap_60"), glm::dmat3(1)), std::numbers::pi, 1e-13);
}

TEST(Integration, EqualWeightEstimatesConverge) {
  Rng rng(4);
  const glm::dmat3 rot = random_rotation(rng);  // off the set's own symmetry axis
  for (const auto& f : test_integrands()) {
    double coarse = std::fabs(integrate(fibonacci_points(1000), f, rot) - f.exact);
    double fine = std::fabs(integrate(fibonacci_points(100000), f, rot) - f.exact);
    EXPECT_LT(fine, f.name.rfind("cap_", 0) == 0 ? 1e-3 : 1e-6) << f.name;
    EXPECT_LT(fine, coarse / 10) << f.name;
  }
}

// E_R[(estimate of Y_l0)^2] = 4 pi P(l) / N over Haar rotations (addition theorem), so the rms
// error of ylm_l measures the spectrum at l.
TEST(Integration, ZonalHarmonicErrorsMatchThePowerSpectrum) {
  Points p = fibonacci_points(64);
  auto spectrum = angular_power_spectrum(p, 8);
  auto errors = integration_errors(p, 4000, 5);
  for (const auto& e : errors) {
    if (e.name.rfind("ylm_", 0) != 0) continue;
    uint32_t l = uint32_t(std::stoi(e.name.substr(4)));
    EXPECT_NEAR(e.rms / std::sqrt(4 * std::numbers::pi * spectrum[l] / 64), 1.0, 0.08) << e.name;
  }
}

TEST(Integration, ErrorsAreDeterministicAndOrdered) {
  Points p = fibonacci_points(500);
  auto a = integration_errors(p, 8, 1), b = integration_errors(p, 8, 1);
  ASSERT_EQ(a.size(), test_integrands().size());
  for (size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].name, test_integrands()[k].name);
    EXPECT_EQ(a[k].rms, b[k].rms);
    EXPECT_LE(a[k].mean_abs, a[k].rms + 1e-18);
    EXPECT_LE(a[k].rms, a[k].max_abs + 1e-18);
  }
  auto r = integration_errors(random_points(500, 1), 8, 1);
  EXPECT_LT(a[0].rms, r[0].rms / 10);  // Fibonacci integrates the polynomial far better than random
}

TEST(Quality, ReportCombinesTheMetrics) {
  QualityReport q = evaluate_quality(fibonacci_points(64));
  EXPECT_EQ(q.n, 64u);
  EXPECT_NEAR(q.energy, 4.0161e-2, 5e-6);
  EXPECT_NEAR(q.energy_ratio, q.energy / (0.8936 * std::pow(64.0, -0.75)), 1e-15);
  EXPECT_NEAR(q.separation_scaled, q.separation.angle * 8, 1e-15);
  EXPECT_NEAR(q.mesh_ratio, q.covering.radius / (q.separation.angle / 2), 1e-15);
  EXPECT_GE(q.mesh_ratio, 1.0);
  EXPECT_TRUE(q.covering.exact);
  EXPECT_EQ(q.integration.size(), test_integrands().size());
}

}  // namespace
}  // namespace sbn
