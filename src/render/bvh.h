#pragma once
// Bounding volume hierarchy over the scene's triangles, built on the CPU (binned SAH) and
// flattened depth-first for the shader: an interior node's left child follows it, its
// right child is at `index`; a leaf holds `count` > 0 triangles from `index` in `order`.
#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

#include "render/scene.h"

namespace sbn::render {

struct BvhNode {  // 32 bytes: two vec4 in the shader (.w read with floatBitsToUint)
  glm::vec3 lo;
  uint32_t index;
  glm::vec3 hi;
  uint32_t count;
};
static_assert(sizeof(BvhNode) == 32);

struct Bvh {
  std::vector<BvhNode> nodes;
  std::vector<uint32_t> order;  // triangle indices in leaf order
  uint32_t depth = 0;           // nodes on the longest root-to-leaf path
};

Bvh build_bvh(const Scene& scene, uint32_t max_leaf_size = 4);

struct Ray {
  glm::vec3 origin, direction;
};
struct Hit {
  bool hit = false;
  float t = 0.0f, b1 = 0.0f, b2 = 0.0f;  // distance and barycentrics of corners 1 and 2
  uint32_t triangle = 0;                 // index into the scene's triangles
};

// Closest hit with t in (t_min, t_max) (Moller-Trumbore, both faces), by the BVH or by
// testing every triangle. Used by tests; the shader implements the same traversal.
Hit intersect_bvh(const Scene& scene, const Bvh& bvh, const Ray& ray, float t_min, float t_max);
Hit intersect_all(const Scene& scene, const Ray& ray, float t_min, float t_max);

}  // namespace sbn::render
