#pragma once
// What a scene needs from the render pipeline; each becomes a specialization constant, so
// a scene without an effect gets a pipeline without its code.
#include <cstdint>
#include <string>

#include "render/bvh.h"
#include "render/scene.h"

namespace sbn::render {

struct Features {
  // Visibility rays. Off when nothing can occlude: every triangle lies on or behind the
  // plane of every other (the whole scene is one convex surface, or a single plane), so a
  // ray leaving a surface into its outer half-space hits nothing.
  bool occlusion = true;
  // Base colour texture fetches. Off when no material has a texture.
  bool textures = true;
  // BVH traversal stack entries (the BVH's depth + 1).
  uint32_t stack_size = 64;
};

// `max_convex_work` caps the O(triangles x vertices) convexity test; above it the scene is
// assumed to need occlusion.
// `eye`, when given, is the camera position: a camera inside a convex scene sees its
// inner faces, which can occlude each other, so occlusion stays on.
Features scene_features(const Scene& scene, const Bvh& bvh, const glm::vec3* eye = nullptr,
                        uint64_t max_convex_work = 200'000'000);
// Everything on: the reference against which specialised pipelines are tested.
Features full_features(const Bvh& bvh);

// True when no vertex lies in front of any triangle's plane by more than a tolerance
// relative to the scene's size.
bool scene_is_convex(const Scene& scene, uint64_t max_work = 200'000'000);

std::string describe(const Features& f);  // "occlusion on, textures off, stack 12"

}  // namespace sbn::render
