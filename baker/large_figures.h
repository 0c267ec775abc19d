#pragma once
// What the manifest records of a table above 4096 besides its energy: the order-independent
// figures of its crystal (sphere_delaunay.h) and the order test (large_structure.h), so a
// reader can compare it with a random-start minimum without the points' start.
#include <nlohmann/json.hpp>

#include "large_structure.h"
#include "sets/point_set.h"

namespace sbn {

// {"crystal": {"defects", "six_share", "defects_in_chains"},
//  "order_mixing": {"halves", "parity", "z", "max_z"}}
// order: order_mixing(stored).
nlohmann::json large_set_figures(const Points& stored, const OrderMixing& order);

}  // namespace sbn
