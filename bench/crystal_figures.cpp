// sbn-crystal: the order-independent figures of point sets (baker/sphere_delaunay.h: points
// without six Delaunay neighbours, the share of those in chains) and the stored-order test
// (baker/large_structure.h), one CSV row per file. What docs/scaling.md compares between
// refined-start tables and random-start minima.
#include <cstdio>
#include <string>

#include "cli/args.h"
#include "large_structure.h"
#include "metrics/energy.h"
#include "sets/point_file.h"
#include "sphere_delaunay.h"
#include "util/conjectured_optimum.h"

namespace {

const char* kHelp =
    "usage: sbn-crystal FILE...\n"
    "\n"
    "Prints file,n,energy_ratio,defects,defect_share,defects_in_chains,order_z for each point\n"
    "file ('x y z' lines; for a table: sbn-table dump). energy_ratio: eq. 4 over 0.8936 N^-3/4\n"
    "(exact sum); defects: points without 6 Delaunay neighbours; defects_in_chains: the share\n"
    "of defects next to another; order_z: the stored-order test (at most 6 for a random order).\n";

int run(int argc, char** argv) {
  sbn::Args args(argc, argv, {}, {"help"});
  if (args.has("help")) return std::fputs(kHelp, stdout), 0;
  if (args.positional().empty()) throw sbn::UsageError("at least one point file is needed");
  std::printf("file,n,energy_ratio,defects,defect_share,defects_in_chains,order_z\n");
  for (const std::string& file : args.positional()) {
    sbn::Points p = sbn::read_point_file(file);
    sbn::CrystalFigures c = sbn::crystal_figures(p.size(), sbn::delaunay_edges(sbn::sphere_delaunay(p)));
    std::printf("%s,%zu,%.6f,%u,%.5f,%.4f,%.2f\n", file.c_str(), p.size(),
                sbn::energy(p) / sbn::conjectured_optimum(p.size()), c.defects, 1 - c.six_share, c.defects_in_chains,
                sbn::order_mixing(p).z);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return sbn::run_cli("sbn-crystal", run, argc, argv); }
