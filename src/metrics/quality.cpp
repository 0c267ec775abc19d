#include "metrics/quality.h"

#include <cmath>

#include "metrics/energy.h"
#include "util/conjectured_optimum.h"

namespace sbn {

QualityReport evaluate_quality(const Points& input, const QualityOptions& options) {
  Points points(input.size());  // float32-sourced vectors are unit only to ~1e-7: renormalise in double
  for (size_t i = 0; i < input.size(); ++i) points[i] = input[i] / std::sqrt(glm::dot(input[i], input[i]));
  QualityReport r;
  r.n = points.size();
  const double root_n = std::sqrt(double(r.n));
  r.energy = energy(points);
  r.energy_ratio = r.energy / conjectured_optimum(r.n);
  r.separation = min_separation(points);
  r.separation_scaled = r.separation.angle * root_n;
  r.covering = covering_radius(points);
  r.covering_scaled = r.covering.radius * root_n;
  r.mesh_ratio = mesh_ratio(r.covering.radius, r.separation.angle);
  r.cap = cap_discrepancy(points, options.cap_centres);
  r.integration = integration_errors(points, options.rotations, options.seed);
  return r;
}

}  // namespace sbn
