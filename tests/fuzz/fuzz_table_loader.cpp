// libFuzzer target: the stand-alone table loader on arbitrary bytes. It must never crash,
// and whatever it accepts must be a consistent table of unit vectors.
//
// The custom mutator repairs most mutants after libFuzzer's own mutation: it makes N, the
// payload size and the file length agree (sometimes switching float32 <-> oct32) and
// recomputes both FNV-1a checksums. Without that, almost every mutant stops at a checksum
// and the oct32 decode and the unit-vector check are never reached.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>

#include "tables/table_loader.h"

extern "C" size_t LLVMFuzzerMutate(uint8_t* data, size_t size, size_t max_size);

namespace {

void put_u32(uint8_t* p, uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = uint8_t(v >> (8 * i));
}
void put_u64(uint8_t* p, uint64_t v) {
  put_u32(p, uint32_t(v));
  put_u32(p + 4, uint32_t(v >> 32));
}
uint32_t u32_at(const uint8_t* p) {
  return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}

}  // namespace

#ifndef SBN_FUZZ_NO_REPAIR  // bench/fuzz_reach.sh builds it without, for comparison
extern "C" size_t LLVMFuzzerCustomMutator(uint8_t* data, size_t size, size_t max_size, unsigned int seed) {
  size = LLVMFuzzerMutate(data, size, max_size);
  // One mutant in four keeps whatever libFuzzer made, so the early checks stay covered.
  if (seed % 4 == 0 || size < sbn::kTableHeaderBytes || std::memcmp(data, sbn::kTableMagic, 4) != 0) return size;
  put_u32(data + 4, sbn::kTableVersion);
  put_u32(data + 8, sbn::kTableEndianMarker);
  uint32_t encoding = u32_at(data + 12) & 1;
  if (seed % 4 == 2) encoding ^= 1;  // reinterpret the payload in the other encoding
  size_t per_point = sbn::bytes_per_point(encoding);
  size_t n = (size - sbn::kTableHeaderBytes) / per_point;
  if (n == 0) return size;
  if (n > sbn::kTableMaxN) n = sbn::kTableMaxN;
  size = sbn::kTableHeaderBytes + n * per_point;
  put_u32(data + 12, encoding);
  put_u32(data + 16, uint32_t(n));
  put_u32(data + 20, 0);
  put_u64(data + 32, uint64_t(n * per_point));
  put_u64(data + 40, sbn::fnv1a64(data + sbn::kTableHeaderBytes, n * per_point));
  put_u64(data + 48, sbn::fnv1a64(data, 48));
  return size;
}
#endif

#ifdef SBN_FUZZ_COUNT  // bench/fuzz_reach.sh: how far the executed inputs get
namespace {
struct Counts {
  std::map<std::string, size_t> by_result;
  ~Counts() {
    for (const auto& [name, count] : by_result) std::fprintf(stderr, "reach: %s %zu\n", name.c_str(), count);
  }
} g_counts;
}  // namespace
#endif

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  sbn::TableLoad load = sbn::parse_table(data, size);
#ifdef SBN_FUZZ_COUNT
  ++g_counts.by_result[std::string(sbn::table_error_name(load.error)) +
                       (load.ok() && load.table.encoding == sbn::Encoding::Oct32 ? "(oct32)" : "")];
#endif
  if (!load.ok()) {
    if (load.message.empty()) std::abort();  // every rejection says why
    return 0;
  }
  const sbn::LoadedTable& t = load.table;
  if (t.n == 0 || t.n > sbn::kTableMaxN || t.xyz.size() != size_t(t.n) * 3) std::abort();
  if (!(t.qs >= 0) || !std::isfinite(t.qs)) std::abort();
  for (uint32_t i = 0; i < t.n; ++i) {
    double x = t.xyz[3 * i], y = t.xyz[3 * i + 1], z = t.xyz[3 * i + 2];
    double len = std::sqrt(x * x + y * y + z * z);
    if (!(std::fabs(len - 1.0) <= sbn::kTableUnitTolerance)) std::abort();
  }
  return 0;
}
