#include <set>
#include <stdexcept>

#include "render/variants.h"

namespace sbn::render {

const TableVariant& find_variant(const std::string& set, uint32_t n, bool buffer_path) {
  const TableVariant* progressive = nullptr;
  for (const TableVariant& v : table_variants())
    if (v.progressive && set == v.set && n >= 1 && n <= v.n && (!progressive || v.n < progressive->n)) progressive = &v;
  if (progressive) return *progressive;
  for (const TableVariant& v : table_variants()) {
    const std::string name = v.name;
    const bool forced = name.size() > 7 && name.compare(name.size() - 7, 7, "_buffer") == 0;
    if (set == v.set && n == v.n && forced == buffer_path) return v;
  }
  std::set<std::string> sets;
  std::set<uint32_t> sizes;
  for (const TableVariant& v : table_variants()) {
    sets.insert(v.set);
    if (std::string(v.set) == set) sizes.insert(v.n);
  }
  std::string s, z;
  for (const auto& x : sets) s += (s.empty() ? "" : ", ") + x;
  bool prefixes = false;
  for (const TableVariant& v : table_variants()) prefixes = prefixes || (v.progressive && std::string(v.set) == set);
  for (uint32_t x : sizes) z += std::string(z.empty() ? "" : ", ") + (prefixes ? "1.." : "") + std::to_string(x);
  if (!sets.count(set)) throw std::invalid_argument("unknown point set '" + set + "' (built: " + s + ")");
  throw std::invalid_argument("no " + set + " table with " + std::to_string(n) +
                              " directions in this build (built: " + z +
                              (prefixes ? "; a larger one with sbn-bake --progressive into tables/)"
                                        : "; more with cmake -DSBN_RENDER_SIZES=...)"));
}

}  // namespace sbn::render
