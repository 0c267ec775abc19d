// The bake's last stage: a double-precision descent of eq. 4 that ends at a local minimum.
#include <gtest/gtest.h>

#include <cmath>

#include "metrics/energy.h"
#include "sets/basic_sets.h"
#include "simulation/energy_descent.h"

namespace sbn {
namespace {

double rms(const Points& g) {
  double s = 0;
  for (const auto& v : g) s += glm::dot(v, v);
  return std::sqrt(s / double(g.size()));
}

TEST(EnergyDescent, EndsAtALocalMinimum) {
  Points start = random_points(200, 2);
  DescentResult r = descend_energy(start, {2000, 1e-12, 30});
  EXPECT_LT(r.energy_after, r.energy_before);
  EXPECT_NEAR(r.energy_after, energy(r.points), 1e-15);
  for (const auto& p : r.points) EXPECT_NEAR(glm::length(p), 1.0, 1e-15);
  // The tangential gradient has collapsed by orders of magnitude from the start's.
  EXPECT_LT(r.gradient_rms, 1e-5 * rms(energy_gradient(start)));
  // A second, independent run (other memory, from the result) finds nothing left to gain.
  DescentResult again = descend_energy(r.points, {300, 1e-14, 8});
  EXPECT_LE((r.energy_after - again.energy_after) / r.energy_after, 2e-6);
}

TEST(EnergyDescent, IsDeterministicAndNeverWorse) {
  Points start = random_points(150, 7);
  DescentResult a = descend_energy(start, {200, 1e-10, 30}), b = descend_energy(start, {200, 1e-10, 30});
  ASSERT_EQ(a.points.size(), b.points.size());
  for (size_t i = 0; i < a.points.size(); ++i) EXPECT_EQ(a.points[i], b.points[i]);
  EXPECT_LE(a.energy_after, a.energy_before);
}

TEST(EnergyDescent, GradientMatchesFiniteDifferences) {
  Points p = random_points(40, 3);
  Points g = energy_gradient(p);
  auto e2 = [](const Points& q) {
    double e = energy(q);
    return e * e;
  };
  // Move point 5 along a tangent direction t: dE^2 = g . t h.
  glm::dvec3 t = glm::normalize(glm::cross(p[5], glm::dvec3(0.3, -0.5, 0.8)));
  const double h = 1e-6;
  Points plus = p, minus = p;
  plus[5] = glm::normalize(p[5] + h * t), minus[5] = glm::normalize(p[5] - h * t);
  double fd = (e2(plus) - e2(minus)) / (2 * h);
  EXPECT_NEAR(fd, glm::dot(g[5], t), 1e-6 * std::abs(fd) + 1e-12);
}

TEST(EnergyDescent, RejectsTooFewPoints) {
  EXPECT_THROW(descend_energy(Points{glm::dvec3(0, 0, 1)}), std::invalid_argument);
}

}  // namespace
}  // namespace sbn
