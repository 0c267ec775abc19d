#pragma once
// The Vulkan side of sbn-render: uploads a scene (BVH built on the CPU), its textures and
// an environment map once, then renders with any table variant. One compute invocation
// per pixel; the N directions are split over several dispatches when there are many.
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "device/buffer.h"
#include "device/compute_pipeline.h"
#include "device/device.h"
#include "render/bvh.h"
#include "render/features.h"
#include "render/image.h"
#include "render/reference.h"
#include "render/scene.h"
#include "render/variants.h"

namespace sbn::render {

struct RenderOptions {
  uint32_t width = 256, height = 256;
  bool rotate = false;                // seeded random rotation of the set per pixel
  bool global_rotation = false;       // with rotate: one random rotation for the whole image
  uint32_t seed = 1;                  // rotation seed (same seed, same image)
  float env_intensity = 1.0f;         // scales the environment
  uint32_t samples_per_dispatch = 0;  // 0: about 2^24 / pixels, 1..64
  uint32_t sample_count = 0;          // the table's first K points; 0: all (progressive tables: any K)
  uint32_t first_sample = 0;          // with sample_count: points [first, first + K), e.g. frame t's
                                      // block t K (progressive tables' aligned blocks)
  std::optional<Features> features;   // default: scene_features (tests force full_features)
  std::optional<Camera> camera;       // default: the scene's, else frame_scene
};

struct RenderResult {
  Image image;        // linear RGB
  Features features;  // what the pipeline was specialised with
  Camera camera;
  double device_seconds = 0.0;  // sum of the dispatches' timestamp intervals
  uint32_t dispatches = 0;
  // Counted by the shader per pixel (each at most N) and summed here in 64 bits.
  uint64_t visibility_rays = 0, texture_fetches = 0;
  uint32_t max_loop_iterations = 0;  // the most one pixel's invocation ran in one dispatch
};

class Renderer {
 public:
  // Throws std::invalid_argument for an empty scene or environment.
  Renderer(const Device& device, const Scene& scene, const Image& environment);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  RenderResult render(const TableVariant& table, const RenderOptions& options);
  // The reference: the weighted directions of an environment quadrature (reference.h),
  // built from the same map this renderer was given. No rotation (throws).
  RenderResult render(const Quadrature& quadrature, const RenderOptions& options);
  // Replaces the environment map (the scene, BVH and compiled pipelines stay).
  void set_environment(const Image& environment);
  const Bvh& bvh() const { return bvh_; }
  // The features of the scene (what render() uses by default).
  Features features() const;
  Camera default_camera(float aspect) const;

 private:
  struct Buffers;
  RenderResult run(const uint32_t* spirv, size_t spirv_bytes, uint32_t n, const Buffer& table, const Buffer& quadrature,
                   bool weighted, const RenderOptions& options);
  // The pipeline of this module and specialization, compiled on first use.
  ComputePipeline& pipeline_for(const uint32_t* spirv, size_t spirv_bytes, const Features& features, bool weighted,
                                const RenderOptions& options);
  const Device& device_;
  Scene scene_;
  Bvh bvh_;
  float ray_offset_;
  uint32_t env_width_, env_height_;
  std::unique_ptr<Buffers> buffers_;
  // Pipelines by (module, specialization): compiling one costs lavapipe seconds, a
  // dispatch at 64 x 64 milliseconds, and statistics render thousands of images.
  std::map<std::pair<const uint32_t*, std::vector<SpecConstant>>, std::unique_ptr<ComputePipeline>> pipelines_;
};

}  // namespace sbn::render
