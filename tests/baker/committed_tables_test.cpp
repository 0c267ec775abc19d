// Property tests of the committed tables/ (the product): structure-free, at a local minimum
// of eq. 4, and below the tables they replaced. Reads tables/ only; no Vulkan.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "large_structure.h"
#include "metrics/energy.h"
#include "metrics/prefix_energy.h"
#include "metrics/structure.h"
#include "progressive_bake.h"
#include "public_starts.h"
#include "sets/basic_sets.h"
#include "simulation/energy_descent.h"
#include "sphere_delaunay.h"
#include "tables/manifest.h"
#include "tables/table_loader.h"
#include "tuner.h"
#include "util/conjectured_optimum.h"

namespace sbn {
namespace {

const std::string kDir = SBN_COMMITTED_TABLES;

Points points_of(const ManifestEntry& e) {
  TableLoad load = load_table(kDir + "/" + e.bin);
  EXPECT_TRUE(load.ok()) << e.bin << ": " << load.message;
  Points p;
  for (size_t i = 0; i + 2 < load.table.xyz.size(); i += 3)
    p.push_back(glm::dvec3(load.table.xyz[i], load.table.xyz[i + 1], load.table.xyz[i + 2]));
  return p;
}

TEST(CommittedTables, EverySizeIsBelowTheTableItReplaced) {
  // tables/ as of commit 359ac55 (Fibonacci warm starts above N = 1024, no eq. 4 descent).
  // N = 32 was already within 1e-7 of the best minimum found; matching it counts there.
  const std::map<uint32_t, double> before = {{32, 6.684540e-2},   {64, 3.973047e-2},  {128, 2.357994e-2},
                                             {256, 1.400907e-2},  {512, 8.324399e-3}, {1024, 4.948395e-3},
                                             {2048, 2.940812e-3}, {4096, 1.748306e-3}};
  Manifest m = read_manifest(kDir + "/manifest.json");
  for (const auto& [n, e_before] : before) {
    bool found = false;
    for (const auto& e : m.tables) {
      if (e.n != n || e.progressive) continue;
      found = true;
      double e_now = energy(points_of(e));
      if (n == 32) {
        EXPECT_LT(e_now, e_before * (1 + 1e-7)) << "N=" << n;
      } else {
        EXPECT_LT(e_now, e_before) << "N=" << n;
      }
    }
    EXPECT_TRUE(found) << "no table for N=" << n;
  }
}

TEST(CommittedTables, EveryTableIsStructureFree) {
  Manifest m = read_manifest(kDir + "/manifest.json");
  ASSERT_FALSE(m.tables.empty());
  for (const auto& e : m.tables) {
    if (e.progressive) continue;  // its prefixes: CommittedTables.ProgressivePrefixes
    const auto& s = e.tuning.at("structure");
    EXPECT_FALSE(s.at("structured").get<bool>()) << e.name << ": " << s.at("verdict");
    Points p = points_of(e);
    const std::string start = e.tuning.at("start").get<std::string>();
    // Every table records its crystal figures, those of the stored floats.
    CrystalFigures c = crystal_figures(p.size(), delaunay_edges(sphere_delaunay(p)));
    EXPECT_EQ(e.tuning.at("crystal").at("defects").get<uint32_t>(), c.defects) << e.name;
    const bool from_file = start.rfind("womersley:", 0) == 0 || start.rfind("search:", 0) == 0;
    if (start.rfind("refined:", 0) == 0 || from_file) {
      // Above 4096 a refined smaller table, or a set of baker/starts: the set stays close to
      // its start by design, so the stored order (a seeded shuffle) is judged, recomputed here.
      EXPECT_TRUE(e.n > 4096 || from_file) << e.name;
      EXPECT_LE(order_mixing(p).z, kMaxOrderZ) << e.name;
      if (p.size() >= kMinRoughnessN && p.size() <= 2048) {
        EXPECT_LE(spectral_roughness(p), kMaxSpectralRoughness) << e.name;
      }
      continue;
    }
    EXPECT_EQ(start.rfind("random:", 0), 0u) << e.name << ": not a random start";
    // Recomputed from the stored floats: the spectral part where it is judged, and the
    // neighbour memory against the recorded random start.
    uint64_t seed = std::stoull(start.substr(7));
    EXPECT_LE(neighbour_memory(p, random_points(e.n, seed)), kMaxNeighbourMemory) << e.name;
    if (p.size() >= kMinRoughnessN && p.size() <= 2048) {
      EXPECT_LE(spectral_roughness(p), kMaxSpectralRoughness) << e.name;
    }
  }
}

TEST(CommittedTables, SmallTablesAreAtOrBelowThePolishedStarts) {
  // The published minimal-energy sets and the searched minima (baker/starts/), descended on
  // eq. 4 to convergence, are anchors every table must meet; the sizes whose polish takes about
  // two seconds or less here (every size is in docs/best-known.md, bench/best_known.sh).
  Manifest m = read_manifest(kDir + "/manifest.json");
  int checked = 0;
  for (const auto& e : m.tables) {
    if (e.n > 512 || e.progressive) continue;
    std::vector<PublicStart> starts = find_starts(default_public_starts_dir(), e.n);
    ASSERT_TRUE(!starts.empty() && starts[0].settings_key == "published_start")
        << e.name << ": baker/starts has no published set";
    for (const PublicStart& start : starts) {
      DescentResult r = descend_energy(start.points, TuneSettings{}.converged_descent);
      // The table is stored as float32: rounding a minimum raised its energy by up to 1.2e-10
      // here (N = 256), so "at" means within 1e-9.
      EXPECT_LE(energy(points_of(e)), r.energy_after * (1 + 1e-9)) << e.name << " against " << start.name;
      ++checked;
    }
  }
  EXPECT_GE(checked, 5);  // 32 ... 512, and the searched minima of those sizes
}

TEST(CommittedTables, LargeTablesReachTheTargetRatioExactly) {
  // Above 4096 the bake descends on an approximate sum; the energy recorded is the exact one on
  // the stored floats, and it is within 1.0015 of the conjectured optimum.
  Manifest m = read_manifest(kDir + "/manifest.json");
  for (const auto& e : m.tables) {
    if (e.n <= 4096 || e.progressive) continue;
    double exact = energy(points_of(e));
    EXPECT_NEAR(exact, e.energy, 1e-12 * exact) << e.name;
    EXPECT_LE(exact, 1.0015 * conjectured_optimum(e.n)) << e.name;
  }
}

TEST(CommittedTables, SmallTablesSitAtALocalMinimumOfEq4) {
  // The check the tables must pass: a double-precision local optimiser, a few hundred iterations from the
  // stored table, lowers it by at most 2e-6 (relative). Every size, with its timing, is in
  // bench/local_minimum_check.sh; here the sizes that take well under a second.
  Manifest m = read_manifest(kDir + "/manifest.json");
  for (const auto& e : m.tables) {
    if (e.n > 256 || e.progressive) continue;
    DescentResult r = descend_energy(points_of(e), {300, 0, 8});
    EXPECT_LE((r.energy_before - r.energy_after) / r.energy_before, 2e-6) << e.name;
  }
}

// The committed manifest, its progressive entry and the standalone tables' energies by size.
struct CommittedProgressive {
  Manifest manifest;
  std::map<uint32_t, double> standalone;
  const ManifestEntry* table = nullptr;  // into manifest.tables
};

void read_committed_progressive(CommittedProgressive& c) {
  c.manifest = read_manifest(kDir + "/manifest.json");
  for (const auto& e : c.manifest.tables) {
    if (e.progressive)
      c.table = &e;
    else
      c.standalone[e.n] = e.energy;
  }
}

// The committed progressive table, recomputed from its stored floats: the manifest's prefix
// report (worst, bands, aligned blocks) is true, every aligned block of 16..N/2 points is
// within 1.30 of the optimum, the median prefix is below the greedy sequence's the manifest
// records, every power-of-two prefix is within 15% of the standalone table of its size
// (docs/progressive.md has the targets and what they cost), and the prefixes from 512 on are
// structure-free by the spectral measure.
TEST(CommittedTables, ProgressivePrefixes) {
  CommittedProgressive c;
  read_committed_progressive(c);
  ASSERT_NE(c.table, nullptr) << "tables/ has no progressive table";
  const ManifestEntry* prog = c.table;
  const std::map<uint32_t, double>& standalone = c.standalone;
  Points p = points_of(*prog);
  std::vector<double> e = prefix_energies(p);
  EXPECT_NEAR(e.back(), prog->energy, 1e-12 * prog->energy);  // another summation order than energy()
  const auto& report = prog->tuning.at("prefixes");
  EXPECT_LT(report.at("median_ratio_to_optimum").get<double>(),
            prog->tuning.at("greedy_sequence").at("median_ratio_to_optimum").get<double>());
  double worst = 0;
  for (uint32_t k = 16; k <= prog->n; ++k) worst = std::max(worst, e[k - 1] / conjectured_optimum(k));
  EXPECT_DOUBLE_EQ(report.at("worst_ratio_to_optimum").get<double>(), worst);
  // The bands and the aligned blocks the manifest reports are the stored floats' own.
  const auto bands = prefix_bands(e);
  ASSERT_EQ(report.at("bands").size(), bands.size());
  for (size_t b = 0; b < bands.size(); ++b) {
    EXPECT_DOUBLE_EQ(report.at("bands")[b].at("median_ratio_to_optimum").get<double>(), bands[b].median);
    EXPECT_DOUBLE_EQ(report.at("bands")[b].at("worst_ratio_to_optimum").get<double>(), bands[b].worst);
  }
  const auto blocks = block_summaries(p);
  ASSERT_EQ(report.at("blocks").size(), blocks.size());
  for (size_t b = 0; b < blocks.size(); ++b) {
    EXPECT_EQ(report.at("blocks")[b].at("size").get<uint32_t>(), blocks[b].from);
    EXPECT_DOUBLE_EQ(report.at("blocks")[b].at("worst_ratio_to_optimum").get<double>(), blocks[b].worst);
    EXPECT_LE(blocks[b].worst, 1.30) << "blocks of " << blocks[b].from;  // every frame of K a good K-point set
  }
  for (uint32_t k = 32; k <= prog->n; k *= 2) {
    ASSERT_TRUE(standalone.count(k)) << k;
    EXPECT_LT(e[k - 1] / standalone.at(k), 1.15) << "k = " << k;
    if (k >= kMinRoughnessN && k <= 2048) {
      Points prefix(p.begin(), p.begin() + k);
      EXPECT_LE(spectral_roughness(prefix), kMaxSpectralRoughness) << "k = " << k;
    }
  }
}

struct SequenceFigures {
  std::vector<RatioSummary> bands, blocks;
  std::map<uint32_t, double> to_standalone;  // every power of two from 32, and N
};

SequenceFigures figures_of(const Points& p, const std::map<uint32_t, double>& standalone) {
  SequenceFigures f;
  std::vector<double> e = prefix_energies(p);
  f.bands = prefix_bands(e);
  f.blocks = block_summaries(p);
  for (uint32_t k = 32; k <= p.size(); k *= 2) f.to_standalone[k] = e[k - 1] / standalone.at(k);
  return f;
}

// The committed progressive table against the greedy eq. 4 sequence of the same size (each
// point maximises its summed chord to the earlier ones, best of 200000 seeded candidates,
// refined: the peer in docs/progressive.md): at or below it on every figure, the median and
// the worst of every prefix band and of every block size, every power of two and the full set
// to the standalone tables.
TEST(CommittedTables, ProgressiveTableIsAtOrBelowTheGreedySequenceOnEveryFigure) {
  CommittedProgressive c;
  read_committed_progressive(c);
  ASSERT_NE(c.table, nullptr) << "tables/ has no progressive table";
  const ManifestEntry* prog = c.table;
  const std::map<uint32_t, double>& standalone = c.standalone;
  Points greedy;
  insert_greedy(greedy, prog->n, 200000, 1);
  const SequenceFigures t = figures_of(points_of(*prog), standalone), g = figures_of(greedy, standalone);
  ASSERT_EQ(t.bands.size(), g.bands.size());
  for (size_t b = 0; b < t.bands.size(); ++b) {
    EXPECT_LE(t.bands[b].median, g.bands[b].median) << "band from " << t.bands[b].from;
    EXPECT_LE(t.bands[b].worst, g.bands[b].worst) << "band from " << t.bands[b].from;
  }
  ASSERT_EQ(t.blocks.size(), g.blocks.size());
  for (size_t b = 0; b < t.blocks.size(); ++b) {
    EXPECT_LE(t.blocks[b].median, g.blocks[b].median) << "blocks of " << t.blocks[b].from;
    EXPECT_LE(t.blocks[b].worst, g.blocks[b].worst) << "blocks of " << t.blocks[b].from;
  }
  for (const auto& [k, r] : t.to_standalone) EXPECT_LE(r, g.to_standalone.at(k)) << "k = " << k;
}

}  // namespace
}  // namespace sbn
