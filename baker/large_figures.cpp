#include "large_figures.h"

#include "sphere_delaunay.h"

namespace sbn {

nlohmann::json large_set_figures(const Points& stored, const OrderMixing& o) {
  CrystalFigures c = crystal_figures(stored.size(), delaunay_edges(sphere_delaunay(stored)));
  return {{"crystal", {{"defects", c.defects}, {"six_share", c.six_share}, {"defects_in_chains", c.defects_in_chains}}},
          {"order_mixing", {{"halves", o.halves}, {"parity", o.parity}, {"z", o.z}, {"max_z", kMaxOrderZ}}}};
}

}  // namespace sbn
