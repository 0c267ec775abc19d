#include "bake_log.h"

#include <cstdarg>
#include <cstdio>
#include <vector>

namespace sbn {

void SizeLog::print(const char* format, ...) const {
  va_list ap, copy;
  va_start(ap, format);
  va_copy(copy, ap);
  std::vector<char> rest(size_t(std::vsnprintf(nullptr, 0, format, copy)) + 1);
  va_end(copy);
  std::vsnprintf(rest.data(), rest.size(), format, ap);
  va_end(ap);
  // One write per line: stderr is unbuffered.
  std::fprintf(stderr, "[%zu/%zu] N=%u %s\n", index, count, n, rest.data());
}

void SizeLog::candidate(const Candidate& c, double elapsed) const {
  if (c.fast)
    print("start=%s eq.4 descent on the near-linear sum: %u iterations, %u builds, %s, E~%.6e (%.1fs elapsed)",
          c.start.c_str(), c.descent.iterations, c.builds, c.descent.stop.c_str(), c.energy, elapsed);
  else if (c.descended)
    print("start=%s eq.4 descent: %u iterations, %s, E=%.6e%s (%.1fs elapsed)", c.start.c_str(), c.descent.iterations,
          c.descent.stop.c_str(), c.energy, c.globally_ordered ? ", globally ordered: refused" : "", elapsed);
  else
    print("start=%s qs=%.4g dynamics: %u iterations, %s, E=%.6e (%.1fs elapsed)", c.start.c_str(), c.qs, c.iterations,
          c.stop.c_str(), c.energy, elapsed);
}

}  // namespace sbn
