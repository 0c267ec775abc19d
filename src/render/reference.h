#pragma once
// The reference for the renderer's integrand: a quadrature of the environment map itself.
// The renderer integrates Lenv(w) V(p, w) max(0, n.w) over the sphere with Lenv the
// bilinear lookup of an equirectangular map. Every texel is split into s x s sub-texels
// (midpoint rule in u and v with each sub-texel's exact solid angle); the sub-texels are
// then merged into at most `directions` cells, greedily splitting the cell with the most
// luminance x angular size, so bright texels (a sun) keep their sub-texels and dim sky
// shares directions; s grows for small maps so that cells can always split. A cell is one direction (its
// luminance-weighted mean) carrying the cell's radiance x solid angle. With `directions` at least the sub-texel count
// the sum is the sub-texel midpoint rule itself. Its error is measured by rendering two settings (docs/rendering.md),
// not assumed.
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "render/image.h"

namespace sbn::render {

struct QuadratureParams {
  uint32_t directions = 16384;  // at most this many cells
  uint32_t subsamples = 2;      // s: sub-texels per texel side, at least (raised up to 16
                                // until the sub-texels outnumber the directions 4 to 1)
};

struct Quadrature {
  // Two entries per direction: (w, 0) with |w| = 1, then (radiance x solid angle, rgb; 0).
  std::vector<glm::vec4> entries;
  uint32_t size() const { return uint32_t(entries.size() / 2); }
};

// Throws std::invalid_argument for an empty map, directions == 0 or subsamples outside 1..16.
Quadrature environment_quadrature(const Image& env, const QuadratureParams& params);

// The renderer's environment lookup (render_common.glsl's env_lookup) in double precision.
glm::dvec3 bilinear_env(const Image& env, double u, double v);

}  // namespace sbn::render
