// The refined start of the sizes above 4096 and the qhull triangulation it stands on.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include "metrics/energy.h"
#include "refined_start.h"
#include "sets/basic_sets.h"
#include "simulation/energy_descent.h"
#include "sphere_delaunay.h"
#include "util/conjectured_optimum.h"

namespace sbn {
namespace {

Points icosahedron() {
  const double g = (1 + std::sqrt(5.0)) / 2;
  Points p;
  for (double a : {-1.0, 1.0})
    for (double b : {-g, g}) p.insert(p.end(), {{0, a, b}, {a, b, 0}, {b, 0, a}});
  for (auto& v : p) v = glm::normalize(v);
  return p;
}

TEST(SphereDelaunay, IcosahedronHasTwentyFacesAndTwelveFiveFoldDefects) {
  auto t = sphere_delaunay(icosahedron());
  EXPECT_EQ(t.size(), 20u);
  auto e = delaunay_edges(t);
  EXPECT_EQ(e.size(), 30u);
  CrystalFigures f = crystal_figures(12, e);
  EXPECT_EQ(f.defects, 12u);
  EXPECT_EQ(f.six_share, 0.0);
  EXPECT_EQ(f.defects_in_chains, 1.0);
}

TEST(SphereDelaunay, EulerHoldsForARelaxedSetAndFewPointsAreDefects) {
  Points p = descend_energy(random_points(800, 4), {200, 0, 8}).points;
  auto t = sphere_delaunay(p);
  EXPECT_EQ(t.size(), 2 * p.size() - 4);
  auto e = delaunay_edges(t);
  EXPECT_EQ(e.size(), 3 * p.size() - 6);
  CrystalFigures f = crystal_figures(p.size(), e);
  EXPECT_GE(f.defects, 12u);
  EXPECT_GT(f.six_share, 0.7);
  EXPECT_THROW(sphere_delaunay(Points(3, glm::dvec3(0, 0, 1))), std::runtime_error);
}

TEST(RefinedStart, FourTimesThePointsDistinctAndUnitLength) {
  Points parent = descend_energy(random_points(500, 2), {200, 0, 8}).points;
  for (uint32_t n : {2000u, 2001u, 2003u}) {
    Points q = refine_by_four(parent, n);
    ASSERT_EQ(q.size(), n);
    for (size_t i = 0; i < parent.size(); ++i) EXPECT_EQ(q[i], glm::normalize(parent[i]));
    for (const auto& v : q) EXPECT_NEAR(glm::length(v), 1.0, 1e-15);
    std::set<std::array<double, 3>> distinct;
    for (const auto& v : q) distinct.insert({v.x, v.y, v.z});
    EXPECT_EQ(distinct.size(), n);
    // A crystal already: far below random points, within 15% of the optimum (the descent
    // takes it the rest of the way), and the same on a rerun.
    EXPECT_LT(energy(q), 1.15 * conjectured_optimum(n));
    EXPECT_LT(energy(q), 0.5 * energy(random_points(n, 9)));
    EXPECT_EQ(refine_by_four(parent, n), q);
  }
  EXPECT_THROW(refine_by_four(parent, 1993), std::invalid_argument);  // 4M - 6 = 1994 at least
  EXPECT_THROW(refine_by_four(Points(3, glm::dvec3(1, 0, 0)), 6), std::invalid_argument);
}

TEST(RefinedStart, ShuffleIsSeededAndAPermutation) {
  Points p = random_points(1000, 1), a = p, b = p, c = p;
  seeded_shuffle(a, 7);
  seeded_shuffle(b, 7);
  seeded_shuffle(c, 8);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  EXPECT_NE(a, p);
  auto key = [](const glm::dvec3& v) { return std::array<double, 3>{v.x, v.y, v.z}; };
  std::vector<std::array<double, 3>> x, y;
  for (size_t i = 0; i < p.size(); ++i) x.push_back(key(p[i])), y.push_back(key(a[i]));
  std::sort(x.begin(), x.end());
  std::sort(y.begin(), y.end());
  EXPECT_EQ(x, y);
}

TEST(RefinedStart, ParentsAreAddedRecursivelyAndFirst) {
  std::vector<uint32_t> added;
  auto all = with_refinement_parents({64, 4096, 65536}, 4096, added);
  EXPECT_EQ(all, (std::vector<uint32_t>{64, 4096, 16384, 65536}));
  EXPECT_EQ(added, (std::vector<uint32_t>{16384}));
  added.clear();
  all = with_refinement_parents({8193}, 4096, added);
  EXPECT_EQ(all, (std::vector<uint32_t>{2048, 8193}));
  EXPECT_EQ(added, (std::vector<uint32_t>{2048}));
}

}  // namespace
}  // namespace sbn
