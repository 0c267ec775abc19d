// The bucket-grid structure measure of the sizes above 4096 gives the brute-force numbers.
#include <gtest/gtest.h>

#include "large_structure.h"
#include "metrics/structure.h"
#include "sets/basic_sets.h"
#include "simulation/energy_descent.h"

namespace sbn {
namespace {

TEST(LargeStructure, NeighbourMemoryEqualsTheBruteForce) {
  Points start = random_points(1500, 2);
  Points relaxed = descend_energy(start, {60, 0, 8}).points;
  EXPECT_EQ(neighbour_memory_local(relaxed, start), neighbour_memory(relaxed, start));
  Points other = random_points(1500, 9);
  EXPECT_EQ(neighbour_memory_local(other, start), neighbour_memory(other, start));
  EXPECT_EQ(neighbour_memory_local(start, start), 1.0);
}

TEST(LargeStructure, AntipodalFractionEqualsTheBruteForce) {
  Points half = random_points(400, 3), sym = half;
  for (const auto& p : half) sym.push_back(-p);
  EXPECT_EQ(antipodal_fraction_local(sym), 1.0);
  EXPECT_EQ(antipodal_fraction_local(sym), antipodal_fraction(sym));
  Points mixed = random_points(800, 4);
  mixed.resize(600);
  for (size_t i = 0; i < 100; ++i) mixed.push_back(-mixed[i]);
  EXPECT_EQ(antipodal_fraction_local(mixed), antipodal_fraction(mixed));
  EXPECT_GT(antipodal_fraction_local(mixed), 0.2);
}

TEST(LargeStructure, VerdictFollowsTheMemory) {
  Points start = random_points(1000, 5);
  StructureReport same = measure_structure_large(start, start);
  EXPECT_TRUE(same.structured);
  StructureReport other = measure_structure_large(random_points(1000, 6), start);
  EXPECT_FALSE(other.structured);
  EXPECT_EQ(other.verdict, "structure-free");
  EXPECT_FALSE(other.roughness_judged);
}

}  // namespace
}  // namespace sbn
