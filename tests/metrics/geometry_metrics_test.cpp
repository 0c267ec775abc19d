// Energy, separation, covering radius, mesh ratio and cap discrepancy against polyhedra with
// known answers and against brute force.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "metrics/cap_discrepancy.h"
#include "metrics/covering.h"
#include "metrics/energy.h"
#include "metrics/separation.h"
#include "sets/basic_sets.h"
#include "sets/healpix.h"
#include "sets/rng.h"

namespace sbn {
namespace {

const double kPhi = (1 + std::sqrt(5.0)) / 2;

Points octahedron() { return {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}}; }

Points cube() {
  Points p;
  for (int i = 0; i < 8; ++i) p.push_back(glm::normalize(glm::dvec3(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1)));
  return p;
}

Points icosahedron() {  // cyclic permutations of (0, +-1, +-phi)
  Points p;
  for (int s = 0; s < 4; ++s) {
    double a = s & 1 ? 1 : -1, b = s & 2 ? kPhi : -kPhi;
    p.push_back(glm::normalize(glm::dvec3(0, a, b)));
    p.push_back(glm::normalize(glm::dvec3(a, b, 0)));
    p.push_back(glm::normalize(glm::dvec3(b, 0, a)));
  }
  return p;
}

double angle(glm::dvec3 a, glm::dvec3 b) { return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)); }

// O(N^4) reference: the largest empty circumcircle over all triples (both circumcentres).
double brute_force_covering(const Points& p) {
  double best = 0;
  for (size_t a = 0; a < p.size(); ++a)
    for (size_t b = a + 1; b < p.size(); ++b)
      for (size_t c = b + 1; c < p.size(); ++c) {
        glm::dvec3 nrm = glm::cross(p[b] - p[a], p[c] - p[a]);
        if (glm::length(nrm) < 1e-12) continue;
        for (double sign : {1.0, -1.0}) {
          glm::dvec3 cc = sign * glm::normalize(nrm);
          double r = angle(cc, p[a]);
          bool empty = std::all_of(p.begin(), p.end(), [&](const glm::dvec3& q) { return angle(cc, q) >= r - 1e-12; });
          if (empty) best = std::max(best, r);
        }
      }
  return best;
}

Points random_cap_cluster(uint32_t in_cap, uint32_t elsewhere, uint64_t seed) {
  Points all = random_points(20 * in_cap + elsewhere, seed), p;
  uint32_t a = 0, b = 0;
  for (const auto& x : all) {
    if (x.z > 0.95 && a < in_cap)
      p.push_back(x), ++a;
    else if (x.z <= 0.95 && b < elsewhere)
      p.push_back(x), ++b;
  }
  return p;
}

TEST(Energy, SphericalFibonacci64MatchesPaper) { EXPECT_NEAR(energy(fibonacci_points(64)), 4.0161e-2, 5e-6); }

TEST(Separation, Polyhedra) {
  EXPECT_NEAR(min_separation(octahedron()).angle, std::numbers::pi / 2, 1e-15);
  EXPECT_NEAR(min_separation(cube()).angle, std::acos(1.0 / 3.0), 1e-15);
  EXPECT_NEAR(min_separation(icosahedron()).angle, std::atan(2.0), 1e-15);
  EXPECT_TRUE(std::isinf(min_separation({{0, 0, 1}}).angle));
}

TEST(Separation, ClosePairKeepsItsDigitsAndIsNamed) {
  Points p = fibonacci_points(100);
  const double eps = 1e-7;
  p.push_back(glm::normalize(p[42] + eps * glm::normalize(glm::cross(p[42], glm::dvec3(0, 0, 1)))));
  Separation s = min_separation(p);
  EXPECT_NEAR(s.angle, std::atan(eps), 1e-14);  // acos(dot) would be off by ~1e-9 here
  EXPECT_EQ(s.i, 42u);
  EXPECT_EQ(s.j, 100u);
}

TEST(Covering, Polyhedra) {
  const double face_octa = std::acos(1 / std::sqrt(3.0));  // face centre (1,1,1)/sqrt3 to (1,0,0)
  Covering o = covering_radius(octahedron());
  EXPECT_TRUE(o.exact);
  EXPECT_NEAR(o.radius, face_octa, 1e-14);
  EXPECT_NEAR(std::fabs(o.hole.x * o.hole.y * o.hole.z), std::pow(3.0, -1.5), 1e-14);  // a face centre
  EXPECT_NEAR(covering_radius(cube()).radius, face_octa, 1e-14);  // face centre (1,0,0) to a vertex
  // Icosahedron: face centre (1,1,1)/sqrt3 to (0,1,phi)/|.|: cos = phi^2 / sqrt(3 (phi + 2)).
  EXPECT_NEAR(covering_radius(icosahedron()).radius, std::acos(kPhi * kPhi / std::sqrt(3 * (kPhi + 2))), 1e-14);
  EXPECT_NEAR(mesh_ratio(o.radius, std::numbers::pi / 2), face_octa / (std::numbers::pi / 4), 1e-15);
}

TEST(Covering, MatchesBruteForceOnRandomAndClusteredSets) {
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    Points p = random_points(uint32_t(8 + 4 * seed), seed);
    Covering c = covering_radius(p);
    ASSERT_TRUE(c.exact) << "seed " << seed;
    EXPECT_NEAR(c.radius, brute_force_covering(p), 1e-12) << "seed " << seed;
  }
  Points cl = random_cap_cluster(40, 16, 9);  // cells of very different sizes: the search must grow
  Covering c = covering_radius(cl);
  ASSERT_TRUE(c.exact);
  EXPECT_NEAR(c.radius, brute_force_covering(cl), 1e-12);
}

TEST(Covering, ExactBoundsProbeOnLargerSets) {
  for (const Points& p : {fibonacci_points(2000), random_points(2000, 3), healpix_points(768)}) {
    Covering exact = covering_radius(p), probe = covering_radius_probe(p, 200000);
    EXPECT_TRUE(exact.exact);
    EXPECT_LE(probe.radius, exact.radius + 1e-15);
    EXPECT_GT(probe.radius, exact.radius - 5e-3);
    double nearest = std::numbers::pi;  // the hole really is that far from every point
    for (const auto& x : p) nearest = std::min(nearest, angle(exact.hole, x));
    EXPECT_NEAR(nearest, exact.radius, 1e-12);
  }
}

TEST(Covering, HolesOfAHemisphereOrMoreFallBackToProbes) {
  Covering one = covering_radius({{0, 0, 1}});
  EXPECT_FALSE(one.exact);
  EXPECT_NEAR(one.radius, std::numbers::pi, 0.02);
  Covering two = covering_radius({{0, 0, 1}, {0, 0, -1}});
  EXPECT_FALSE(two.exact);
  EXPECT_NEAR(two.radius, std::numbers::pi / 2, 1e-4);  // the probes nearest the equator sit at z = +-1/65536
  Points north;
  for (const auto& x : random_points(400, 5))
    if (x.z > 0.2) north.push_back(x);
  Covering n = covering_radius(north);
  EXPECT_FALSE(n.exact);
  EXPECT_GT(n.radius, std::numbers::pi / 2);
}

TEST(CapDiscrepancy, KnownExtremes) {
  // One point: a tiny cap around it holds all the mass, so the sup approaches 1.
  CapDiscrepancy one = cap_discrepancy({{0, 0, 1}});
  EXPECT_GT(one.sup, 0.99);
  EXPECT_LE(one.sup, 1.0);
  // Antipodal pair: no cap holds one point with less area than 0, none misses both with area >= 1/2.
  CapDiscrepancy two = cap_discrepancy({{0, 0, 1}, {0, 0, -1}});
  EXPECT_GT(two.sup, 0.49);
  EXPECT_LE(two.sup, 0.5 + 1e-15);
}

TEST(CapDiscrepancy, ReportedCapReproducesTheValueAndOrdersSets) {
  Points p = random_points(3000, 11);
  CapDiscrepancy d = cap_discrepancy(p, 256);
  long closed = 0, open = 0;
  for (const auto& x : p) closed += glm::dot(x, d.centre) >= d.height, open += glm::dot(x, d.centre) > d.height;
  double area = (1 - d.height) / 2;
  double best = std::max(std::fabs(double(closed) / p.size() - area), std::fabs(double(open) / p.size() - area));
  EXPECT_NEAR(best, d.sup, 1e-15);
  EXPECT_LT(cap_discrepancy(fibonacci_points(3000), 256).sup, d.sup / 3);  // low discrepancy vs random
  EXPECT_EQ(cap_discrepancy(p, 256).sup, d.sup);                           // deterministic
}

}  // namespace
}  // namespace sbn
