#include "metrics/integration.h"

#include <cmath>
#include <numbers>

#include "metrics/legendre.h"
#include "metrics/rotation.h"

namespace sbn {
namespace {

// ln cosh x without overflow: |x| + log1p(exp(-2|x|)) - ln 2.
double log_cosh(double x) { return std::fabs(x) + std::log1p(std::exp(-2 * std::fabs(x))) - std::log(2.0); }

Integrand zonal(uint32_t l) {
  const double norm = std::sqrt((2.0 * l + 1.0) / (4.0 * std::numbers::pi));
  return {"ylm_" + std::to_string(l), 0.0, [l, norm](const glm::dvec3& p) { return norm * legendre(l, p.z); }};
}

}  // namespace

const std::vector<Integrand>& test_integrands() {
  static const std::vector<Integrand> list = {
      {"polynomial", 216.0 * std::numbers::pi / 35.0,
       [](const glm::dvec3& p) {
         double x = p.x, y = p.y, z = p.z;
         return 1 + x + y * y + x * x * y + x * x * x * x + y * y * y * y * y + x * x * y * y * z * z;
       }},
      {"tanh_step", 4.0 * std::numbers::pi,
       [](const glm::dvec3& p) { return 1.0 + std::tanh(-9.0 * (p.x + p.y - p.z)); }},
      {"cap_step", 2.0 * std::numbers::pi, [](const glm::dvec3& p) { return p.z > 0.0 ? 1.0 : 0.0; }},
      // Off-centre versions: an antipodally symmetric set integrates the two above exactly.
      {"tanh_cap", 2.0 * std::numbers::pi * (2.0 + (log_cosh(4.5) - log_cosh(13.5)) / 9.0),
       [](const glm::dvec3& p) { return 1.0 + std::tanh(9.0 * (p.z - 0.5)); }},
      {"cap_60", std::numbers::pi, [](const glm::dvec3& p) { return p.z > 0.5 ? 1.0 : 0.0; }},
      zonal(1),
      zonal(2),
      zonal(4),
      zonal(8),
  };
  return list;
}

double integrate(const Points& points, const Integrand& integrand, const glm::dmat3& rotation) {
  double sum = 0.0, comp = 0.0;  // Kahan: the sum of N terms of size ~1 keeps all its digits
  for (const auto& x : points) {
    double y = integrand.f(rotation * x) - comp;
    double t = sum + y;
    comp = (t - sum) - y;
    sum = t;
  }
  return 4.0 * std::numbers::pi * sum / double(points.size());
}

std::vector<IntegrationError> integration_errors(const Points& points, uint32_t rotations, uint64_t seed) {
  Rng rng(seed);
  std::vector<glm::dmat3> rs;
  for (uint32_t k = 0; k < rotations; ++k) rs.push_back(random_rotation(rng));
  const auto& fs = test_integrands();
  std::vector<std::vector<double>> err(fs.size(), std::vector<double>(rs.size()));
#pragma omp parallel for collapse(2) schedule(dynamic, 1)
  for (long f = 0; f < long(fs.size()); ++f)
    for (long k = 0; k < long(rs.size()); ++k) err[f][k] = integrate(points, fs[f], rs[k]) - fs[f].exact;
  std::vector<IntegrationError> out;
  for (size_t f = 0; f < fs.size(); ++f) {
    IntegrationError e{fs[f].name, fs[f].exact, 0.0, 0.0, 0.0};
    for (double d : err[f]) e.mean_abs += std::fabs(d), e.rms += d * d, e.max_abs = std::max(e.max_abs, std::fabs(d));
    if (!rs.empty()) e.mean_abs /= rs.size(), e.rms = std::sqrt(e.rms / rs.size());
    out.push_back(e);
  }
  return out;
}

}  // namespace sbn
