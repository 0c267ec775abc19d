#pragma once
// The conjectured optimum of the paper's energy (eq. 4) for large N: 0.8936 * N^(-3/4),
// the yardstick of every "ratio to optimum" the tools print and the manifest stores.
#include <cmath>
#include <cstddef>

namespace sbn {

// sqrt only (correctly rounded everywhere, unlike pow), so manifests are identical across
// platforms.
inline double conjectured_optimum(size_t n) {
  double r = std::sqrt(double(n));
  return 0.8936 / (r * std::sqrt(r));  // N^(3/4) = sqrt(N) * N^(1/4)
}

}  // namespace sbn
