#pragma once
// A progressive table's manifest entry from its bake_progressive run.
#include <cstdint>
#include <nlohmann/json.hpp>

#include "progressive_bake.h"
#include "tables/manifest.h"

namespace sbn {

// settings: progressive_settings_json; fibonacci_energy: spherical Fibonacci's at this size.
TableSetEntry progressive_entry(const ProgressiveBake& pb, uint32_t n, const nlohmann::json& settings,
                                double fibonacci_energy);

}  // namespace sbn
