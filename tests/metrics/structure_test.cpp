// The structure measure tells constructions (lattices, nets, spirals) from blue noise, and
// does not flag random points, relaxed random starts or the symmetry of small optima.
#include <gtest/gtest.h>

#include "metrics/energy.h"
#include "metrics/structure.h"
#include "sets/basic_sets.h"
#include "sets/low_discrepancy.h"
#include "simulation/energy_descent.h"

namespace sbn {
namespace {

TEST(Structure, ConstructionsAreFlagged) {
  for (uint32_t n : {512u, 1024u, 2048u}) {
    for (const auto& [name, pts] :
         {std::pair{"fibonacci", fibonacci_points(n)}, std::pair{"hammersley", hammersley_points(n)},
          std::pair{"lp", lp_points(n)}, std::pair{"sobol", sobol_points(n)}}) {
      StructureReport r = measure_structure(pts);
      EXPECT_TRUE(r.structured) << name << " N=" << n << " roughness " << r.roughness;
      EXPECT_GT(r.roughness, kMaxSpectralRoughness) << name << " N=" << n;
    }
  }
}

TEST(Structure, RandomPointsPass) {
  for (uint32_t n : {512u, 1024u, 2048u})
    for (uint64_t seed = 1; seed <= 4; ++seed) {
      StructureReport r = measure_structure(random_points(n, seed));
      EXPECT_FALSE(r.structured) << "N=" << n << " seed " << seed << " roughness " << r.roughness;
      EXPECT_TRUE(r.roughness_judged);
    }
}

TEST(Structure, RelaxedRandomStartPassesAndRelaxedLatticeIsFlagged) {
  // eq. 4 descended from a random start: even, and free of its start's pattern.
  const uint32_t n = 512;
  Points start = random_points(n, 3);
  DescentResult relaxed = descend_energy(start, {300, 1e-10, 30});
  StructureReport r = measure_structure(relaxed.points, start);
  EXPECT_FALSE(r.structured) << r.verdict << " roughness " << r.roughness << " memory " << r.memory;
  EXPECT_LT(relaxed.energy_after, energy(fibonacci_points(n)));
  // The same descent from spherical Fibonacci keeps the lattice's neighbours.
  Points fib = fibonacci_points(n);
  DescentResult lattice = descend_energy(fib, {300, 1e-10, 30});
  StructureReport f = measure_structure(lattice.points, fib);
  EXPECT_TRUE(f.structured) << f.verdict << " memory " << f.memory;
  EXPECT_GT(f.memory, kMaxNeighbourMemory);
}

TEST(Structure, SmallSetsAreJudgedByTheirStartOnly) {
  // Below N = 512 the spectrum is not judged: the 12-point optimum (an icosahedron), whose
  // P(l) has exact zeros, is not penalised for its symmetry.
  Points ico = descend_energy(random_points(12, 1), {400, 1e-12, 30}).points;
  StructureReport r = measure_structure(ico);
  EXPECT_FALSE(r.roughness_judged);
  EXPECT_FALSE(r.structured) << r.verdict;
  EXPECT_DOUBLE_EQ(antipodal_fraction(ico), 1.0);  // the icosahedron is centrally symmetric
}

TEST(Structure, AntipodalFractionAndMemoryHaveTheirExtremes) {
  Points half = random_points(100, 9), sym;
  for (const auto& p : half) sym.push_back(p), sym.push_back(-p);
  EXPECT_DOUBLE_EQ(antipodal_fraction(sym), 1.0);
  EXPECT_LT(antipodal_fraction(random_points(200, 9)), 0.05);
  Points pts = random_points(300, 4);
  EXPECT_DOUBLE_EQ(neighbour_memory(pts, pts), 1.0);
  EXPECT_NEAR(neighbour_memory(pts, random_points(300, 5)), 0.0, 0.05);  // unrelated sets: chance only
  EXPECT_THROW(neighbour_memory(pts, random_points(299, 5)), std::invalid_argument);
}

}  // namespace
}  // namespace sbn
