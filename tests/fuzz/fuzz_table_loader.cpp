// libFuzzer target: the stand-alone table loader on arbitrary bytes. It must never crash,
// and whatever it accepts must be a consistent table of unit vectors.
#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "tables/table_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  sbn::TableLoad load = sbn::parse_table(data, size);
  if (!load.ok()) {
    if (load.message.empty()) std::abort();  // every rejection says why
    return 0;
  }
  const sbn::LoadedTable& t = load.table;
  if (t.n == 0 || t.n > sbn::kTableMaxN || t.xyz.size() != size_t(t.n) * 3) std::abort();
  for (uint32_t i = 0; i < t.n; ++i) {
    double x = t.xyz[3 * i], y = t.xyz[3 * i + 1], z = t.xyz[3 * i + 2];
    double len = std::sqrt(x * x + y * y + z * z);
    if (!(std::fabs(len - 1.0) <= sbn::kTableUnitTolerance)) std::abort();
  }
  return 0;
}
