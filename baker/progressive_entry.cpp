#include "progressive_entry.h"

namespace sbn {

TableSetEntry progressive_entry(const ProgressiveBake& pb, uint32_t n, const nlohmann::json& settings,
                                double fibonacci_energy) {
  TableSetEntry b;
  b.table.n = n;
  b.table.qs = 0;  // no dynamics: the descent has no charge
  b.table.law = "chord";
  b.table.progressive = true;
  for (const auto& p : pb.points) b.table.xyz.insert(b.table.xyz.end(), {float(p.x), float(p.y), float(p.z)});
  b.table.energy = pb.energy;
  b.tuning = pb.tuning;
  b.tuning["settings"] = settings;
  b.tuning["fibonacci_energy"] = fibonacci_energy;
  b.tuning["stages"] = nlohmann::json::array({{{"stage", "progressive-descent"}, {"method", "lbfgs-double"}}});
  return b;
}

}  // namespace sbn
