#include "metrics/prefix_energy.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "util/conjectured_optimum.h"

namespace sbn {

std::vector<double> prefix_energies(const Points& points) {
  const long n = long(points.size());
  std::vector<double> xs(n), ys(n), zs(n), column(n, 0.0);
  for (long i = 0; i < n; ++i) {
    glm::dvec3 u = points[i] / std::sqrt(glm::dot(points[i], points[i]));
    xs[i] = u.x, ys[i] = u.y, zs[i] = u.z;
  }
  // column[j] = sum_{i<j} |x_i - x_j|: what point j adds to every prefix that holds it.
#pragma omp parallel for schedule(dynamic, 32)
  for (long j = 1; j < n; ++j) {
    double s = 0.0;
#pragma omp simd reduction(+ : s)
    for (long i = 0; i < j; ++i) {
      double dx = xs[i] - xs[j], dy = ys[i] - ys[j], dz = zs[i] - zs[j];
      s += std::sqrt(dx * dx + dy * dy + dz * dz);
    }
    column[j] = s;
  }
  std::vector<double> out(n);
  double sum = 0.0, comp = 0.0;  // Kahan over the columns, in order
  for (long k = 1; k <= n; ++k) {
    double y = column[k - 1] - comp, t = sum + y;
    comp = (t - sum) - y;
    sum = t;
    double e2 = 4.0 / 3.0 - 2.0 * sum / (double(k) * double(k));
    out[k - 1] = std::sqrt(std::max(e2, 0.0));
  }
  return out;
}

PrefixRatios prefix_ratios(const std::vector<double>& energies, uint32_t from) {
  const size_t n = energies.size();
  if (from < 1 || from > n) throw std::invalid_argument("prefix_ratios: from must be in 1..N");
  PrefixRatios r;
  for (size_t k = from; k <= n; ++k) {
    double x = energies[k - 1] / conjectured_optimum(k);
    r.ratio.push_back(x);
    if (x > r.worst) r.worst = x, r.worst_k = uint32_t(k);
  }
  std::vector<double> sorted = r.ratio;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  r.median = sorted[sorted.size() / 2];
  return r;
}

std::vector<double> block_energies(const Points& points, uint32_t block) {
  if (block < 1) throw std::invalid_argument("block_energies: blocks need at least one point");
  const size_t count = points.size() / block;
  std::vector<double> out(count);
  for (size_t t = 0; t < count; ++t) {
    Points b(points.begin() + long(t * block), points.begin() + long((t + 1) * block));
    out[t] = prefix_energies(b).back();
  }
  return out;
}

namespace {

RatioSummary summarise(const std::vector<double>& ratio, uint32_t from, uint32_t to, uint32_t first_at) {
  RatioSummary s{from, to, uint32_t(ratio.size())};
  for (size_t i = 0; i < ratio.size(); ++i)
    if (ratio[i] > s.worst) s.worst = ratio[i], s.worst_at = first_at + uint32_t(i);
  std::vector<double> sorted = ratio;
  std::nth_element(sorted.begin(), sorted.begin() + long(sorted.size() / 2), sorted.end());
  s.median = sorted[sorted.size() / 2];  // the upper middle one, as prefix_ratios
  return s;
}

}  // namespace

std::vector<RatioSummary> prefix_bands(const std::vector<double>& energies) {
  const uint32_t n = uint32_t(energies.size());
  std::vector<RatioSummary> out;
  for (uint32_t lo = 16; lo <= n; lo *= 4) {
    const uint32_t hi = 4 * lo >= n ? n : 4 * lo - 1;  // the last band ends at N
    std::vector<double> r;
    for (uint32_t k = lo; k <= hi; ++k) r.push_back(energies[k - 1] / conjectured_optimum(k));
    out.push_back(summarise(r, lo, hi, lo));
    if (hi == n) break;
  }
  return out;
}

std::vector<RatioSummary> block_summaries(const Points& points) {
  std::vector<RatioSummary> out;
  for (uint32_t k = 16; 2 * size_t(k) <= points.size(); k *= 2) {
    std::vector<double> r;
    for (double e : block_energies(points, k)) r.push_back(e / conjectured_optimum(k));
    out.push_back(summarise(r, k, k, 0));
  }
  return out;
}

}  // namespace sbn
