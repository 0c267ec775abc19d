#pragma once
// The lines sbn-bake prints to stderr while it bakes, each starting "[k/K] N=n".
#include <cstddef>
#include <cstdint>
#include <string>

#include "tuner.h"

namespace sbn {

struct SizeLog {
  size_t index = 0;  // 1-based position in --sizes
  size_t count = 0;  // sizes in --sizes
  uint32_t n = 0;

  // "[k/K] N=n " + the printf-formatted rest, and a newline.
  void print(const char* format, ...) const __attribute__((format(printf, 2, 3)));
  // One finished stage of a candidate (tune_size's progress callback).
  void candidate(const Candidate& c, double elapsed_seconds) const;
};

}  // namespace sbn
