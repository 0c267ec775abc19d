#pragma once
// The "settings" object of each manifest entry: everything that decides a table's points.
// A table whose stored settings equal these is current and kept (unless --force).
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "public_starts.h"
#include "simulation/progressive_build.h"
#include "tuner.h"

namespace sbn {

// A plain table of size n, baked with `settings` on the device named `device`; `starts`: the
// size's sets of baker/starts, each recorded under its settings key.
nlohmann::json plain_settings_json(const TuneSettings& settings, uint32_t n, const std::string& device,
                                   const std::string& tool_version, const std::vector<PublicStart>& starts = {});

// A progressive table (no device: the descent runs on the CPU).
nlohmann::json progressive_settings_json(const ProgressiveOptions& options, const std::string& tool_version);

}  // namespace sbn
