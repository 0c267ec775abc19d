// libFuzzer target: the --sizes parser on arbitrary text. It either rejects the spec with
// a message or returns a sorted list of distinct sizes in [2, kMaxBakeSize].
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "size_spec.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string spec(reinterpret_cast<const char*>(data), size);
  try {
    auto sizes = sbn::parse_size_spec(spec);
    if (sizes.empty()) std::abort();
    for (size_t i = 0; i < sizes.size(); ++i) {
      if (sizes[i] < 2 || sizes[i] > sbn::kMaxBakeSize) std::abort();
      if (i > 0 && sizes[i] <= sizes[i - 1]) std::abort();
    }
  } catch (const std::invalid_argument& e) {
    if (std::string(e.what()).empty()) std::abort();
  }
  return 0;
}
