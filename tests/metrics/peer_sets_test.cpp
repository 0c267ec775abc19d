// Peer sets: first points against hand-computed values, HEALPix's equal-area rings, and the
// by-name dispatcher.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <numbers>
#include <stdexcept>

#include "sets/healpix.h"
#include "sets/low_discrepancy.h"
#include "sets/named_sets.h"

namespace sbn {
namespace {

TEST(PeerSets, RadicalInversesByHand) {
  // i in binary -> mirrored digits: 1 = .1, 2 = .01, 3 = .11, 4 = .001, 5 = .101, 6 = .011
  const double vdc[] = {0, 0.5, 0.25, 0.75, 0.125, 0.625, 0.375, 0.875};
  // Sobol dim 2: v_1 = .1, v_2 = .11, v_3 = .101 (m = 1, 3, 5); point i = xor of v_k over bits of i.
  const double sob[] = {0, 0.5, 0.75, 0.25, 0.625, 0.125, 0.375, 0.875};
  // LP: columns .1, .11, .111: 4 -> .111 = 0.875, 5 -> .1 ^ .111 = .011, 6 -> .11 ^ .111 = .001.
  const double lp[] = {0, 0.5, 0.75, 0.25, 0.875, 0.375, 0.125, 0.625};
  for (uint32_t i = 0; i < 8; ++i) {
    EXPECT_EQ(radical_inverse2(i), vdc[i]) << i;
    EXPECT_EQ(sobol2(i), sob[i]) << i;
    EXPECT_EQ(lp_radical_inverse(i), lp[i]) << i;
  }
  EXPECT_EQ(radical_inverse2(0x80000000u), 0x1.0p-32);
  EXPECT_EQ(sobol2(8), 15.0 / 16.0);  // m_4 = 15
}

// In Gray-code order the first two dimensions are the published (e.g. scipy, Joe-Kuo) sequence
// (0,0) (.5,.5) (.75,.25) (.25,.75) (.375,.375) (.875,.875) (.625,.125) (.125,.625).
TEST(PeerSets, SobolMatchesPublishedGrayCodeSequence) {
  const double dim1[] = {0, 0.5, 0.75, 0.25, 0.375, 0.875, 0.625, 0.125};
  const double dim2[] = {0, 0.5, 0.25, 0.75, 0.375, 0.875, 0.125, 0.625};
  for (uint32_t i = 0; i < 8; ++i) {
    EXPECT_EQ(radical_inverse2(i ^ (i >> 1)), dim1[i]) << i;
    EXPECT_EQ(sobol2(i ^ (i >> 1)), dim2[i]) << i;
  }
}

// 2^m points of a (0,m,2)-net put exactly one point in each elementary interval
// [a 2^-k, (a+1) 2^-k) x [b 2^-(m-k), (b+1) 2^-(m-k)).
TEST(PeerSets, LowDiscrepancyNetsAreZeroMTwoNets) {
  const uint32_t m = 8, n = 1u << m;
  auto is_net = [&](auto uv) {
    for (uint32_t k = 0; k <= m; ++k) {
      std::map<std::pair<uint32_t, uint32_t>, int> hits;
      for (uint32_t i = 0; i < n; ++i) {
        auto [u, v] = uv(i);
        hits[{uint32_t(u * (1u << k)), uint32_t(v * (1u << (m - k)))}]++;
      }
      if (hits.size() != n) return false;
    }
    return true;
  };
  EXPECT_TRUE(is_net([&](uint32_t i) { return std::pair{double(i) / n, radical_inverse2(i)}; }));
  EXPECT_TRUE(is_net([&](uint32_t i) { return std::pair{radical_inverse2(i), sobol2(i)}; }));
  EXPECT_TRUE(is_net([&](uint32_t i) { return std::pair{double(i) / n, lp_radical_inverse(i)}; }));
  EXPECT_FALSE(is_net([&](uint32_t i) { return std::pair{double(i) / n, double(i) / n}; }));  // the check can fail
}

TEST(PeerSets, FirstSpherePointsByHand) {
  // Hammersley i = 1 of N = 4: u = 1/4, v = 1/2 -> z = 1/2, phi = pi, r = sqrt(3)/2.
  Points h = hammersley_points(4);
  EXPECT_NEAR(h[0].z, 1.0, 1e-15);  // u = 0: the north pole
  EXPECT_NEAR(h[1].x, -std::sqrt(3.0) / 2, 1e-15);
  EXPECT_NEAR(h[1].y, 0.0, 1e-15);
  EXPECT_NEAR(h[1].z, 0.5, 1e-15);
  // Sobol i = 2: u = 1/4, v = 3/4 -> z = 1/2, phi = 3 pi / 2.
  Points s = sobol_points(4);
  EXPECT_NEAR(s[2].x, 0.0, 1e-15);
  EXPECT_NEAR(s[2].y, -std::sqrt(3.0) / 2, 1e-15);
  EXPECT_NEAR(s[2].z, 0.5, 1e-15);
  // LP i = 3 of N = 4: u = 3/4, v = 1/4 -> z = -1/2, phi = pi / 2.
  Points l = lp_points(4);
  EXPECT_NEAR(l[3].x, 0.0, 1e-15);
  EXPECT_NEAR(l[3].y, std::sqrt(3.0) / 2, 1e-15);
  EXPECT_NEAR(l[3].z, -0.5, 1e-15);
}

TEST(PeerSets, HealpixSizes) {
  EXPECT_EQ(healpix_nside(12), 1u);
  EXPECT_EQ(healpix_nside(48), 2u);
  EXPECT_EQ(healpix_nside(12 * 64 * 64), 64u);
  EXPECT_EQ(healpix_nside(24), 0u);
  EXPECT_EQ(healpix_nside(100), 0u);
  EXPECT_EQ(healpix_sizes_near(100), "48 (Nside 2) or 108 (Nside 3)");
  EXPECT_THROW(healpix_points(100), std::invalid_argument);
}

TEST(PeerSets, HealpixNside1IsThreeRingsOfFour) {
  Points p = healpix_points(12);
  ASSERT_EQ(p.size(), 12u);
  const double z[] = {2.0 / 3, 0.0, -2.0 / 3};
  for (int r = 0; r < 3; ++r)
    for (int j = 0; j < 4; ++j) EXPECT_NEAR(p[4 * r + j].z, z[r], 1e-15);
  EXPECT_NEAR(std::atan2(p[0].y, p[0].x), std::numbers::pi / 4, 1e-15);  // ring 1 starts at pi/4 ...
  EXPECT_NEAR(std::atan2(p[4].y, p[4].x), 0.0, 1e-15);                   // ... the equator at 0
}

// Equal area, exactly: the cap above ring i's centre holds all pixels of rings < i plus half
// of ring i, so that count equals the cap's area in pixels, (1 - z_i)/2 * N.
TEST(PeerSets, HealpixRingsAreEqualArea) {
  for (uint32_t k : {1u, 2u, 3u, 8u, 13u}) {
    const uint32_t n = 12 * k * k;
    Points p = healpix_points(n);
    ASSERT_EQ(p.size(), n);
    size_t start = 0, rings = 0;
    while (start < n) {
      size_t end = start;
      while (end < n && p[end].z == p[start].z) ++end;
      ++rings;
      const uint32_t i = uint32_t(rings);
      double z = i < k ? 1.0 - double(i) * i / (3.0 * k * k)
                       : (i <= 3 * k ? (4.0 * k - 2.0 * i) / (3.0 * k)
                                     : -(1.0 - double(4 * k - i) * (4 * k - i) / (3.0 * k * k)));
      EXPECT_NEAR(p[start].z, z, 1e-14) << "Nside " << k << " ring " << i;
      size_t count = end - start, want = i < k ? 4 * i : (i <= 3 * k ? 4 * k : 4 * (4 * k - i));
      EXPECT_EQ(count, want) << "Nside " << k << " ring " << i;
      EXPECT_NEAR(start + 0.5 * count, (1.0 - p[start].z) / 2.0 * n, 1e-9) << "Nside " << k << " ring " << i;
      start = end;
    }
    EXPECT_EQ(rings, 4 * k - 1);
  }
}

TEST(PeerSets, NamedSetsGiveNUnitVectors) {
  for (const auto& m : named_set_methods()) {
    const uint32_t n = m == "healpix" ? 192 : 200;
    Points p = generate_named_set(m, n, 7);
    ASSERT_EQ(p.size(), n) << m;
    for (const auto& x : p) EXPECT_NEAR(glm::length(x), 1.0, 1e-14) << m;
  }
  EXPECT_EQ(generate_named_set("random", 50, 3), generate_named_set("random", 50, 3));
  EXPECT_NE(generate_named_set("random", 50, 3), generate_named_set("random", 50, 4));
}

TEST(PeerSets, NamedSetErrorsSayWhatIsWrong) {
  auto message = [](const std::string& m, uint32_t n) {
    try {
      generate_named_set(m, n, 1);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  EXPECT_NE(message("halton", 64).find("unknown point set 'halton'"), std::string::npos);
  EXPECT_NE(message("halton", 64).find("sobol"), std::string::npos);
  EXPECT_NE(message("healpix", 64).find("48 (Nside 2) or 108 (Nside 3)"), std::string::npos);
  EXPECT_NE(message("sobol", 0).find("N >= 1"), std::string::npos);
}

// src/sets/named_sets.def is the one list: the README, the error message and the table
// names follow it.
TEST(PeerSets, RegistryReachesReadmeAndMessages) {
  std::ifstream in(SBN_SOURCE_DIR "/README.md");
  ASSERT_TRUE(in) << "cannot read README.md";
  const std::string readme((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string choices = "`--method " + joined(named_set_methods(), "|") + "`";
  EXPECT_NE(readme.find(choices), std::string::npos) << "README.md should list " << choices;
  std::string message;
  try {
    generate_named_set("halton", 64, 1);
  } catch (const std::invalid_argument& e) {
    message = e.what();
  }
  for (const NamedSet& s : named_sets()) {
    EXPECT_NE(message.find(std::string(s.name)), std::string::npos) << message;
    // A rendered set's name is a table stem and a GLSL macro prefix: [a-z][a-z0-9_]*.
    const std::string name(s.name);
    EXPECT_TRUE(!name.empty() && name[0] >= 'a' && name[0] <= 'z' &&
                name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") == std::string::npos)
        << name;
    EXPECT_FALSE(s.label.empty()) << name;
  }
}

}  // namespace
}  // namespace sbn
