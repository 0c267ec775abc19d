#include "metrics/spectrum.h"

#include <algorithm>
#include <cmath>

namespace sbn {
namespace {
constexpr long kChunk = 16;  // rows per partial sum
}

std::vector<double> angular_power_spectrum(const Points& points, uint32_t lmax) {
  const long n = long(points.size());
  if (n == 0) return std::vector<double>(size_t(lmax) + 1, 0.0);
  const long chunks = (n + kChunk - 1) / kChunk;
  const size_t L = size_t(lmax) + 1;
  std::vector<double> partial(size_t(chunks) * L, 0.0);
  // Recurrence coefficients: P_{l+1} = a_l t P_l - b_l P_{l-1}.
  std::vector<double> a(L), b(L);
  for (size_t l = 1; l < L; ++l) a[l] = (2.0 * l + 1.0) / (l + 1.0), b[l] = double(l) / (l + 1.0);
#pragma omp parallel
  {
    std::vector<double> t(n), p0(n), p1(n);
#pragma omp for schedule(dynamic, 1)
    for (long c = 0; c < chunks; ++c) {
      double* acc = &partial[size_t(c) * L];
      for (long i = c * kChunk; i < std::min(n, (c + 1) * kChunk); ++i) {
        const long m = n - i - 1;  // pairs j > i, counted twice below
        const glm::dvec3 x = points[i];
        for (long k = 0; k < m; ++k) t[k] = glm::dot(x, points[i + 1 + k]);
        acc[0] += 1.0 + 2.0 * m;
        if (L < 2) continue;
        double s = 0.0;
#pragma omp simd reduction(+ : s)
        for (long k = 0; k < m; ++k) p0[k] = 1.0, p1[k] = t[k], s += t[k];
        acc[1] += 1.0 + 2.0 * s;
        for (size_t l = 1; l + 1 < L; ++l) {
          const double al = a[l], bl = b[l];
          double s2 = 0.0;
#pragma omp simd reduction(+ : s2)
          for (long k = 0; k < m; ++k) {
            double p2 = al * t[k] * p1[k] - bl * p0[k];
            p0[k] = p1[k], p1[k] = p2, s2 += p2;
          }
          acc[l + 1] += 1.0 + 2.0 * s2;
        }
      }
    }
  }
  std::vector<double> spectrum(L, 0.0);
  for (long c = 0; c < chunks; ++c)
    for (size_t l = 0; l < L; ++l) spectrum[l] += partial[size_t(c) * L + l];
  for (auto& v : spectrum) v /= double(n);
  return spectrum;
}

}  // namespace sbn
