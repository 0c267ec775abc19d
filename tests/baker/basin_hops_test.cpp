// The basin hop's perturbation and the published starts' reader.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "basin_hops.h"
#include "public_starts.h"
#include "sets/basic_sets.h"
#include "tuner.h"

namespace sbn {
namespace {

TEST(BasinHops, JitterIsSeededUnitAndOfTheAskedSize) {
  const Points p = random_points(2000, 7);
  const Points a = jittered(p, 0.3, 11), b = jittered(p, 0.3, 11), c = jittered(p, 0.3, 12);
  ASSERT_EQ(a.size(), p.size());
  EXPECT_EQ(a, b);  // the same seed, the same points, bit for bit
  EXPECT_NE(a, c);
  // The tangential part of an isotropic Gaussian of s per coordinate has mean square 2 s^2.
  const double spacing = std::sqrt(4 * 3.14159265358979323846 / double(p.size()));
  double sum = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    EXPECT_NEAR(glm::length(a[i]), 1.0, 1e-15);
    const double d = std::acos(std::min(1.0, glm::dot(a[i], p[i])));
    sum += d * d;
  }
  const double rms = std::sqrt(sum / double(p.size())) / spacing;
  EXPECT_NEAR(rms, 0.3 * std::sqrt(2.0), 0.02);
}

TEST(BasinHops, FewerHopsWhereDescentsCostMore) {
  EXPECT_EQ(basin_hops(32), 40u);
  EXPECT_EQ(hop_chains(512), 4u);
  EXPECT_EQ(hop_chains(1024), 1u);
  EXPECT_GE(basin_hops(512), basin_hops(1024));
  EXPECT_GE(basin_hops(1024), basin_hops(4096));
  EXPECT_GE(basin_hops(4096), 1u);
  TuneSettings s;
  EXPECT_EQ(hops_at(s, 8192), 0u);  // above fast_above there is no hop stage
  s.hops = 0;
  EXPECT_EQ(hops_at(s, 64), 0u);
}

class PublicStarts : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = std::filesystem::temp_directory_path() / ("sbn_public_starts_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
  }
  void TearDown() override { std::filesystem::remove_all(dir); }
  void write(const std::string& name, const std::string& text) { std::ofstream(dir / name) << text; }
  std::filesystem::path dir;
};

TEST_F(PublicStarts, CommittedSetsAreFoundWithTheirSize) {
  for (uint32_t n : {32u, 64u, 128u, 256u, 512u, 1024u, 2048u, 4096u, 16384u}) {
    auto s = find_public_start(default_public_starts_dir(), n);
    ASSERT_TRUE(s) << n;
    EXPECT_EQ(s->points.size(), n);
    EXPECT_EQ(s->sha256.size(), 64u);
  }
  EXPECT_FALSE(find_public_start(default_public_starts_dir(), 8192));  // none published
}

TEST_F(PublicStarts, MissingIsNoneAndDamagedIsAnError) {
  EXPECT_FALSE(find_public_start(dir.string(), 4));
  write("womersley_me00004.txt", "# four points\n0 0 1\n0 1 0\n1 0 0\n");  // one short
  EXPECT_THROW(find_public_start(dir.string(), 4), std::runtime_error);
  write("womersley_me00004.txt", "0 0 1\n0 1 0\n1 0 0\nnan 0 0\n");
  EXPECT_THROW(find_public_start(dir.string(), 4), std::runtime_error);
  // A FIFO in its place is refused, not read (the read would block).
  std::filesystem::remove(dir / "womersley_me00004.txt");
  ASSERT_EQ(::mkfifo((dir / "womersley_me00004.txt").c_str(), 0600), 0);
  EXPECT_THROW(find_public_start(dir.string(), 4), std::runtime_error);
  std::filesystem::remove(dir / "womersley_me00004.txt");
  write("womersley_me00004.txt", "0 0 1\n0 1 0\n1 0 0\n0 0 -1\n");
  auto a = find_public_start(dir.string(), 4);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->name, "womersley:me00004");
  write("womersley_me00004.txt", "0 0 1\n0 1 0\n1 0 0\n0 0 -1\n\n");  // other bytes, same points
  EXPECT_NE(find_public_start(dir.string(), 4)->sha256, a->sha256);
}

TEST_F(PublicStarts, SearchedMinimaAreStartsOfTheirOwnKind) {
  EXPECT_TRUE(find_starts(dir.string(), 4).empty());
  write("search_00004.txt", "0 0 1\n0 1 0\n1 0 0\n0 0 -1\n");
  std::vector<PublicStart> only = find_starts(dir.string(), 4);
  ASSERT_EQ(only.size(), 1u);
  EXPECT_EQ(only[0].name, "search:00004");
  EXPECT_EQ(only[0].settings_key, "searched_start");
  EXPECT_FALSE(find_public_start(dir.string(), 4));  // not a published set
  write("womersley_me00004.txt", "0 0 1\n0 1 0\n1 0 0\n0 0 -1\n");
  std::vector<PublicStart> both = find_starts(dir.string(), 4);
  ASSERT_EQ(both.size(), 2u);
  EXPECT_EQ(both[0].settings_key, "published_start");  // the published set first
  EXPECT_EQ(both[1].settings_key, "searched_start");
  write("search_00004.txt", "0 0 1\n0 1 0\n");
  EXPECT_THROW(find_starts(dir.string(), 4), std::runtime_error);
}

}  // namespace
}  // namespace sbn
