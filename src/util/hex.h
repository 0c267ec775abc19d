#pragma once
// Integers as C hex literals, the one spelling of checksums in headers, manifests and tool
// output. (The stand-alone loader, tables/table_loader.cpp, keeps its own: it is std-only.)
#include <cstdint>
#include <string>

namespace sbn {

// "0x" + value in lower-case hex, zero-padded to `digits` (hex(0xab, 8) = "0x000000ab").
std::string hex(uint64_t value, int digits);

}  // namespace sbn
