#include "render/features.h"

#include <algorithm>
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
  for (size_t t = 0; t < tris; ++t) {
    const glm::vec3& p0 = scene.positions[3 * t];
    glm::vec3 n = glm::cross(scene.positions[3 * t + 1] - p0, scene.positions[3 * t + 2] - p0);
    float len = glm::length(n);
    if (!(len > 1e-10f * size * size)) continue;  // a sliver has no reliable plane
    n /= len;
    for (const glm::vec3& v : verts)
      if (glm::dot(n, v - p0) > tolerance) return false;
  }
  return true;
}

Features scene_features(const Scene& scene, const Bvh& bvh, const glm::vec3* eye, uint64_t max_convex_work) {
  Features f;
  f.occlusion = !scene_is_convex(scene, max_convex_work);
  if (!f.occlusion && eye) {
    bool inside = scene.triangle_count() > 0;
    for (size_t t = 0; t < scene.triangle_count() && inside; ++t) {
      const glm::vec3& p0 = scene.positions[3 * t];
      glm::vec3 n = glm::cross(scene.positions[3 * t + 1] - p0, scene.positions[3 * t + 2] - p0);
      if (glm::dot(n, *eye - p0) >= 0.0f) inside = false;
    }
    f.occlusion = inside;
  }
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
  f.occlusion = true;
  f.textures = true;
  f.stack_size = std::max(2u, bvh.depth + 1);
  return f;
}

std::string describe(const Features& f) {
  return std::string("occlusion ") + (f.occlusion ? "on" : "off") + ", textures " + (f.textures ? "on" : "off") +
         ", stack " + std::to_string(f.stack_size);
}

}  // namespace sbn::render
