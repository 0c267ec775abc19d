#include "render/features.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <map>
#include <tuple>

namespace sbn::render {

bool scene_is_convex(const Scene& scene, uint64_t max_work) {
  const size_t tris = scene.triangle_count();
  if (tris == 0) return true;
  // Distinct vertices, so a closed mesh is not tested three times per corner.
  std::map<std::tuple<float, float, float>, int> unique;
  std::vector<glm::vec3> verts;
  for (const glm::vec3& p : scene.positions)
    if (unique.emplace(std::make_tuple(p.x, p.y, p.z), 0).second) verts.push_back(p);
  if (uint64_t(tris) * verts.size() > max_work) return false;
  Bounds b = scene_bounds(scene);
  const float size = std::max(glm::length(b.hi - b.lo), 1e-30f), tolerance = 1e-5f * size;
  // The shader's hit points carry float rounding of the coordinates' magnitude; keep that
  // (a few ulps, 2^-20 here) far below the margin between tolerance and ray offset (9e-5).
  const float extent = std::max(
      {std::abs(b.lo.x), std::abs(b.lo.y), std::abs(b.lo.z), std::abs(b.hi.x), std::abs(b.hi.y), std::abs(b.hi.z)});
  if (!(extent * 0x1p-20f < tolerance)) return false;
  for (size_t t = 0; t < tris; ++t) {
    const glm::vec3& p0 = scene.positions[3 * t];
    glm::vec3 n = glm::cross(scene.positions[3 * t + 1] - p0, scene.positions[3 * t + 2] - p0);
    float len = glm::length(n);
    // A sliver has no reliable plane (a ray leaving it could go anywhere), and float
    // rounding can still make a zero-area one hit.
    if (!(len > 1e-10f * size * size)) return false;
    n /= len;
    for (const glm::vec3& v : verts)
      if (glm::dot(n, v - p0) > tolerance) return false;
  }
  return true;
}

Features scene_features(const Scene& scene, const Bvh& bvh, uint64_t max_convex_work) {
  Features f;
  f.front_occlusion = !scene_is_convex(scene, max_convex_work);
  f.textures = false;
  for (uint32_t m : scene.material)
    if (m < scene.materials.size() && scene.materials[m].texture >= 0 &&
        size_t(scene.materials[m].texture) < scene.textures.size())
      f.textures = true;
  f.stack_size = std::max(2u, bvh.depth + 1);
  return f;
}

Features full_features(const Bvh& bvh) {
  Features f;
  f.front_occlusion = true;
  f.textures = true;
  f.stack_size = std::max(2u, bvh.depth + 1);
  return f;
}

std::string describe(const Features& f) {
  return std::string("front-face occlusion ") + (f.front_occlusion ? "on" : "off") + ", textures " +
         (f.textures ? "on" : "off") + ", stack " + std::to_string(f.stack_size);
}

}  // namespace sbn::render
