#pragma once
// What a scene needs from the render pipeline; each becomes a specialization constant, so
// a scene without an effect gets a pipeline without its code. An effect is switched off
// only where it provably cannot change the image (tests compare against full_features bit
// for bit).
#include <cstdint>
#include <string>

#include "render/bvh.h"
#include "render/scene.h"

namespace sbn::render {

struct Features {
  // Visibility rays from points seen from the front of their triangle. Off when the scene
  // is convex (scene_is_convex): a ray leaving a front face goes into that triangle's outer
  // half-space, where nothing lies. Rays from points seen from the back (the inside of an
  // open bowl, say) are always traced, whatever this says.
  bool front_occlusion = true;
  // Base colour texture fetches. Off when no material has a texture.
  bool textures = true;
  // BVH traversal stack entries (the BVH's depth + 1).
  uint32_t stack_size = 64;
};

// `max_convex_work` caps the O(triangles x vertices) convexity test; above it the scene is
// assumed to need occlusion.
Features scene_features(const Scene& scene, const Bvh& bvh, uint64_t max_convex_work = 200'000'000);
// Everything on: the reference against which specialised pipelines are tested.
Features full_features(const Bvh& bvh);

// True when a visibility ray that leaves any triangle's front face (from the renderer's
// offset origin, into the front half-space) provably hits nothing: no vertex lies in front
// of any triangle's plane by more than a tolerance (1e-5 of the scene's diagonal, a tenth
// of the renderer's ray offset), no triangle is too thin to have a reliable plane, and the
// coordinates are small enough for float rounding to stay far below that margin.
bool scene_is_convex(const Scene& scene, uint64_t max_work = 200'000'000);

std::string describe(const Features& f);  // "front-face occlusion on, textures off, stack 12"

}  // namespace sbn::render
