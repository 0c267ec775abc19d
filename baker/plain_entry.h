#pragma once
// A plain table's manifest entry from its tune_size run: the stored float32 points, their
// exact energy, and the "tuning" record (stages, candidates, structure).
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "tables/manifest.h"
#include "tuner.h"

namespace sbn {

struct StoredTable {
  Table table;               // r's points as stored (float32)
  Points unit;               // the same points in double, as the energy and structure measures read them
  double exact_seconds = 0;  // of table.energy, recomputed exactly on the stored floats
};

// At the fast sizes table.energy is the bake's one O(N^2) sum.
StoredTable plain_table(const TuneResult& r, uint32_t n, Law law);

struct PlainTuning {
  nlohmann::json settings;  // plain_settings_json for this size
  double fibonacci_energy = 0;
  double exact_energy = 0;   // the table's
  double exact_seconds = 0;  // of the exact sum
  bool fast = false;         // above TuneSettings::fast_above: no dynamics, the near-linear sum
  uint32_t parent_n = 0;     // with fast: the table the start refined
  double parent_energy = 0;
};

// The entry's "tuning" object; unit: StoredTable::unit.
nlohmann::json plain_tuning_json(const TuneResult& r, const Points& unit, Law law, const PlainTuning& t);

}  // namespace sbn
