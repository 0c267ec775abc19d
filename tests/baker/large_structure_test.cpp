// The bucket-grid structure measure of the sizes above 4096 gives the brute-force numbers.
#include <gtest/gtest.h>

#include <algorithm>

#include "large_structure.h"
#include "metrics/structure.h"
#include "refined_start.h"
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

TEST(LargeStructure, VerdictFollowsTheOrder) {
  Points start = random_points(1000, 5);
  // Sorted by height, the halves are two caps: almost no point has its nearest neighbour in
  // the other half.
  Points sorted = start;
  std::sort(sorted.begin(), sorted.end(), [](const glm::dvec3& a, const glm::dvec3& b) { return a.z < b.z; });
  StructureReport caps = measure_structure_large(sorted, start, order_mixing(sorted));
  EXPECT_TRUE(caps.structured);
  EXPECT_LT(order_mixing(sorted).halves, 0.2);
  // The same points in a seeded shuffled order pass, and the memory is reported, not judged.
  Points shuffled = sorted;
  seeded_shuffle(shuffled, 3);
  StructureReport mixed = measure_structure_large(shuffled, shuffled, order_mixing(shuffled));
  EXPECT_FALSE(mixed.structured);
  EXPECT_EQ(mixed.verdict, "structure-free");
  EXPECT_EQ(mixed.memory, 1.0);
  EXPECT_FALSE(mixed.roughness_judged);
}

TEST(LargeStructure, ARandomOrderMixesAsChanceSays) {
  // Over 20 seeded random sets the z stays below the threshold and the shares near 1.
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    OrderMixing m = order_mixing(random_points(2000, seed));
    EXPECT_LT(m.z, kMaxOrderZ) << "seed " << seed;
    EXPECT_NEAR(m.halves, 1.0, 0.1) << "seed " << seed;
    EXPECT_NEAR(m.parity, 1.0, 0.1) << "seed " << seed;
  }
  // Interleaved by parity (even indices one hemisphere): caught by the parity split.
  Points p = random_points(2000, 7);
  std::stable_partition(p.begin(), p.end(), [](const glm::dvec3& v) { return v.z > 0; });
  Points interleaved;
  for (size_t i = 0, j = p.size() / 2; j < p.size(); ++i, ++j) interleaved.push_back(p[i]), interleaved.push_back(p[j]);
  EXPECT_GT(order_mixing(interleaved).z, kMaxOrderZ);
}

}  // namespace
}  // namespace sbn
