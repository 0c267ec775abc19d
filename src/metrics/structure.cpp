#include "metrics/structure.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <stdexcept>
#include <utility>

#include "metrics/spectrum.h"

namespace sbn {

SpectrumBand roughness_band(size_t n) {
  double ring = 1.9 * std::sqrt(double(n));
  SpectrumBand b;
  b.lo = uint32_t(std::max(1.0, std::ceil(0.5 * ring)));
  b.hi = uint32_t(std::max(double(b.lo + 4), std::floor(1.4 * ring)));
  return b;
}

double spectral_roughness(const std::vector<double>& spectrum, size_t n) {
  SpectrumBand b = roughness_band(n);
  if (spectrum.size() <= b.hi) throw std::invalid_argument("spectral_roughness: spectrum shorter than the band");
  // P(l) of a set is >= 0 and, in the band, of order 1e-4..10; the floor only keeps ln finite.
  auto ln = [&](uint32_t l) { return std::log(std::max(spectrum[l], 1e-12)); };
  std::vector<double> d2;
  for (uint32_t l = b.lo + 1; l < b.hi; ++l) d2.push_back(std::abs(ln(l + 1) - 2.0 * ln(l) + ln(l - 1)));
  auto mid = d2.begin() + d2.size() / 2;
  std::nth_element(d2.begin(), mid, d2.end());
  return *mid;
}

double spectral_roughness(const Points& points) {
  return spectral_roughness(angular_power_spectrum(points, roughness_band(points.size()).hi), points.size());
}

namespace {
// Unordered k-nearest-neighbour pairs (by chord distance; ties broken by index), brute force.
std::set<std::pair<uint32_t, uint32_t>> knn_pairs(const Points& p, uint32_t k) {
  const size_t n = p.size();
  std::set<std::pair<uint32_t, uint32_t>> pairs;
  std::vector<std::pair<double, uint32_t>> d(n);
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = 0; j < n; ++j) {
      glm::dvec3 v = p[i] - p[j];
      d[j] = {i == j ? INFINITY : glm::dot(v, v), uint32_t(j)};
    }
    size_t m = std::min<size_t>(k, n - 1);
    std::partial_sort(d.begin(), d.begin() + m, d.end());
    for (size_t q = 0; q < m; ++q) pairs.insert(std::minmax(uint32_t(i), d[q].second));
  }
  return pairs;
}
}  // namespace

double neighbour_memory(const Points& now, const Points& start, uint32_t k) {
  if (now.size() != start.size()) throw std::invalid_argument("neighbour_memory: sets differ in size");
  if (now.size() < 2) throw std::invalid_argument("neighbour_memory: needs at least 2 points");
  auto a = knn_pairs(now, k), b = knn_pairs(start, k);
  size_t kept = 0;
  for (const auto& e : a) kept += b.count(e);
  const double chance = std::min(1.0, double(k) / double(now.size() - 1));
  if (chance >= 1) return 1;  // every pair is a neighbour pair: nothing to measure
  return (double(kept) / double(a.size()) - chance) / (1 - chance);
}

double antipodal_fraction(const Points& points) {
  const long n = long(points.size());
  if (n < 2) return 0;
  const double tol = 0.01 * std::sqrt(4.0 * std::numbers::pi / double(n));  // chord ~ angle at this scale
  long paired = 0;
#pragma omp parallel for reduction(+ : paired)
  for (long i = 0; i < n; ++i) {
    const glm::dvec3 a = -points[i];
    for (long j = 0; j < n; ++j)
      if (j != i && glm::length(points[j] - a) < tol) {
        ++paired;
        break;
      }
  }
  return double(paired) / double(n);
}

StructureReport measure_structure(const Points& points, const Points& start) {
  StructureReport r;
  r.roughness = spectral_roughness(points);
  r.roughness_judged = points.size() >= kMinRoughnessN;
  r.antipodal = antipodal_fraction(points);
  if (!start.empty()) r.memory = neighbour_memory(points, start);
  std::string why;
  if (r.roughness_judged && r.roughness > kMaxSpectralRoughness) why = "spiky spectrum (global order)";
  if (r.memory > kMaxNeighbourMemory) why += std::string(why.empty() ? "" : "; ") + "keeps its start's neighbours";
  r.structured = !why.empty();
  if (r.structured)
    r.verdict = "structured: " + why;
  else if (!r.roughness_judged && start.empty())
    r.verdict = "undecided (N < 512 and no start given)";
  else
    r.verdict = "structure-free";
  return r;
}

}  // namespace sbn
