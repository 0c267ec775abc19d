#include "render/renderer.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <glm/geometric.hpp>
#include <stdexcept>

#include "device/buffer.h"
#include "device/commands.h"
#include "device/compute_pipeline.h"
#include "device/timestamps.h"
#include "shaders/render/render_interface.h"

namespace sbn::render {

namespace {

namespace ri = render_interface;
using Push = ri::RenderPush;
// The host's view of the push block must be render.comp's (vec3 + float share 16 bytes).
static_assert(sizeof(Push) == 96);
static_assert(offsetof(Push, eye) == 0 && offsetof(Push, ray_offset) == 12 && offsetof(Push, forward) == 16 &&
              offsetof(Push, env_intensity) == 28 && offsetof(Push, right) == 32 && offsetof(Push, up) == 48);
static_assert(offsetof(Push, width) == 64 && offsetof(Push, height) == 68 && offsetof(Push, env_width) == 72 &&
              offsetof(Push, env_height) == 76 && offsetof(Push, sample_begin) == 80 &&
              offsetof(Push, sample_end) == 84 && offsetof(Push, seed) == 88 && offsetof(Push, flags) == 92);

// The scene records (render_interface.h), std430 on the shader side.
static_assert(sizeof(ri::BvhNodeRecord) == 32 && offsetof(ri::BvhNodeRecord, index) == 12 &&
              offsetof(ri::BvhNodeRecord, hi) == 16 && offsetof(ri::BvhNodeRecord, count) == 28);
static_assert(sizeof(BvhNode) == sizeof(ri::BvhNodeRecord) && offsetof(BvhNode, index) == 12 &&
              offsetof(BvhNode, hi) == 16 && offsetof(BvhNode, count) == 28);  // uploaded as they are
static_assert(sizeof(ri::TriangleRecord) == 48 && offsetof(ri::TriangleRecord, material) == 12 &&
              offsetof(ri::TriangleRecord, e1) == 16 && offsetof(ri::TriangleRecord, e2) == 32);
static_assert(sizeof(ri::TriangleAttributes) == 64 && offsetof(ri::TriangleAttributes, u0) == 12 &&
              offsetof(ri::TriangleAttributes, n1) == 16 && offsetof(ri::TriangleAttributes, v0) == 28 &&
              offsetof(ri::TriangleAttributes, n2) == 32 && offsetof(ri::TriangleAttributes, u1) == 44 &&
              offsetof(ri::TriangleAttributes, v1) == 48 && offsetof(ri::TriangleAttributes, u2) == 52 &&
              offsetof(ri::TriangleAttributes, v2) == 56);
static_assert(sizeof(ri::MaterialRecord) == 32 && offsetof(ri::MaterialRecord, tex) == 16);

constexpr uint32_t kMaxChunk = 64;  // directions per dispatch by default
// Loop iterations one invocation may run in one dispatch. lavapipe's limit, 65535, counts
// a SIMD group's iterations (the union of its lanes'), so stay well below it.
constexpr uint32_t kMaxIterations = 16384;

std::unique_ptr<Buffer> upload(const Device& device, const void* data, size_t bytes) {
  auto b = std::make_unique<Buffer>(device, std::max<size_t>(bytes, 16));
  std::memset(b->data(), 0, b->size());
  if (bytes) std::memcpy(b->data(), data, bytes);
  return b;
}

}  // namespace

struct Renderer::Buffers {
  std::unique_ptr<Buffer> nodes, tris, attrs, materials, texels, env;
};

Renderer::Renderer(const Device& device, const Scene& scene, const Image& environment)
    : device_(device), scene_(scene) {
  if (scene.triangle_count() == 0) throw std::invalid_argument("the scene has no triangles");
  if (environment.width == 0 || environment.height == 0 || environment.channels != 3)
    throw std::invalid_argument("the environment map is empty");
  if (scene_.materials.empty()) scene_.materials.push_back(Material{});
  bvh_ = build_bvh(scene_);
  Bounds b = scene_bounds(scene_);
  ray_offset_ = 1e-4f * std::max(glm::length(b.hi - b.lo), 1e-20f);
  buffers_ = std::make_unique<Buffers>();
  set_environment(environment);

  buffers_->nodes = upload(device, bvh_.nodes.data(), bvh_.nodes.size() * sizeof(BvhNode));
  const size_t tris = scene_.triangle_count();
  std::vector<ri::TriangleRecord> tri(tris);
  std::vector<ri::TriangleAttributes> attr(tris);
  for (size_t i = 0; i < tris; ++i) {
    uint32_t t = bvh_.order[i];
    const glm::vec3* p = &scene_.positions[3 * size_t(t)];
    const glm::vec3* n = &scene_.normals[3 * size_t(t)];
    const glm::vec2* uv = &scene_.uvs[3 * size_t(t)];
    uint32_t mat = std::min<uint32_t>(scene_.material[t], uint32_t(scene_.materials.size() - 1));
    tri[i] = {p[0], mat, p[1] - p[0], 0.0f, p[2] - p[0], 0.0f};
    attr[i] = {n[0], uv[0].x, n[1], uv[0].y, n[2], uv[1].x, uv[1].y, uv[2].x, uv[2].y, 0.0f};
  }
  buffers_->tris = upload(device, tri.data(), tri.size() * sizeof(ri::TriangleRecord));
  buffers_->attrs = upload(device, attr.data(), attr.size() * sizeof(ri::TriangleAttributes));

  std::vector<uint32_t> texels, offsets;
  for (const Texture& t : scene_.textures) {
    offsets.push_back(uint32_t(texels.size()));
    texels.insert(texels.end(), t.rgba8.begin(), t.rgba8.end());
  }
  std::vector<ri::MaterialRecord> mats;
  for (const Material& m : scene_.materials) {
    glm::uvec4 tex(0u);
    if (m.texture >= 0 && size_t(m.texture) < scene_.textures.size()) {
      const Texture& t = scene_.textures[size_t(m.texture)];
      if (t.width && t.height && t.rgba8.size() == size_t(t.width) * t.height)
        tex = glm::uvec4(
            offsets[size_t(m.texture)], t.width, t.height,
            ri::TEXTURE_PRESENT | (t.clamp_s ? ri::TEXTURE_CLAMP_S : 0u) | (t.clamp_t ? ri::TEXTURE_CLAMP_T : 0u));
    }
    mats.push_back({m.base_color, tex});
  }
  buffers_->materials = upload(device, mats.data(), mats.size() * sizeof(ri::MaterialRecord));
  buffers_->texels = upload(device, texels.data(), texels.size() * 4);
}

void Renderer::set_environment(const Image& environment) {
  if (environment.width == 0 || environment.height == 0 || environment.channels != 3)
    throw std::invalid_argument("the environment map is empty");
  env_width_ = environment.width;
  env_height_ = environment.height;
  std::vector<glm::vec4> env(size_t(env_width_) * env_height_);
  for (size_t i = 0; i < env.size(); ++i)
    env[i] = glm::vec4(std::max(0.0f, environment.data[3 * i]), std::max(0.0f, environment.data[3 * i + 1]),
                       std::max(0.0f, environment.data[3 * i + 2]), 0.0f);
  buffers_->env = upload(device_, env.data(), env.size() * sizeof(glm::vec4));
}

Renderer::~Renderer() = default;

Camera Renderer::default_camera(float aspect) const {
  return scene_.camera ? *scene_.camera : frame_scene(scene_, aspect);
}

Features Renderer::features() const { return scene_features(scene_, bvh_); }

RenderResult Renderer::render(const TableVariant& table, const RenderOptions& o) {
  auto table_buffer = upload(device_, table.xyz, table.in_buffer ? size_t(table.n) * 12 : 0);
  auto no_quadrature = upload(device_, nullptr, 0);
  if (o.sample_count > table.n)
    throw std::invalid_argument(std::string(table.name) + " has " + std::to_string(table.n) + " points, not " +
                                std::to_string(o.sample_count));
  if (o.first_sample > 0 && (o.sample_count == 0 || o.first_sample > table.n - o.sample_count))
    throw std::invalid_argument(std::string(table.name) + " has " + std::to_string(table.n) + " points: samples " +
                                std::to_string(o.first_sample) + " .. " +
                                std::to_string(uint64_t(o.first_sample) + o.sample_count) + " do not fit");
  return run(table.spirv, table.spirv_bytes, o.sample_count ? o.sample_count : table.n, *table_buffer, *no_quadrature,
             false, o);
}

RenderResult Renderer::render(const Quadrature& q, const RenderOptions& o) {
  if (o.rotate)
    throw std::invalid_argument("the reference's directions carry the map's radiance and cannot be rotated");
  if (q.size() == 0) throw std::invalid_argument("the reference quadrature is empty");
  if (o.first_sample != 0) throw std::invalid_argument("the reference uses all of its directions");
  // Any variant's module has the weighted path; its table goes unread.
  const TableVariant& any = table_variants().front();
  auto table_buffer = upload(device_, any.xyz, any.in_buffer ? size_t(any.n) * 12 : 0);
  auto quadrature = upload(device_, q.entries.data(), q.entries.size() * sizeof(glm::vec4));
  return run(any.spirv, any.spirv_bytes, q.size(), *table_buffer, *quadrature, true, o);
}

namespace {

// The camera part of the push block: the eye, the unit view direction and the image plane's
// axes scaled to the field of view.
void set_camera(Push& push, const Camera& c, float aspect) {
  glm::vec3 fw = glm::normalize(c.forward);
  glm::vec3 right = glm::cross(fw, c.up);
  if (glm::length(right) < 1e-6f)
    right = glm::cross(fw, std::abs(fw.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0));
  right = glm::normalize(right);
  glm::vec3 up = glm::cross(right, fw);
  float th = std::tan(0.5f * c.yfov);
  push.eye = c.position;
  push.forward = fw;
  push.right = glm::vec4(right * th * aspect, 0.0f);
  push.up = glm::vec4(up * th, 0.0f);
}

// Sums the per-pixel counters (visibility rays, texture fetches, loop iterations) into the
// result and refuses a render whose loops came near lavapipe's limit; copies the image out.
void read_back(const Buffer& out, const Buffer& counts, const RenderOptions& o, uint32_t chunk, RenderResult& result) {
  const size_t pixels = size_t(o.width) * o.height;
  const uint32_t* count = counts.as<uint32_t>();
  uint32_t most = 0;
  for (size_t i = 0; i < pixels; ++i) {
    result.visibility_rays += count[4 * i];
    result.texture_fetches += count[4 * i + 1];
    most = std::max(most, count[4 * i + 2]);
  }
  result.max_loop_iterations = most;
  if (most > kMaxIterations)
    throw std::runtime_error("a pixel ran " + std::to_string(most) +
                             " loop iterations in one dispatch (lavapipe ends loops at 65535 "
                             "per SIMD group); use fewer samples per dispatch (" +
                             std::to_string(chunk) + " now)");
  result.image = Image(o.width, o.height, 3);
  const float* px = out.as<float>();
  for (size_t i = 0; i < pixels; ++i)
    for (int k = 0; k < 3; ++k) result.image.data[3 * i + size_t(k)] = px[4 * i + size_t(k)];
}

}  // namespace

ComputePipeline& Renderer::pipeline_for(const uint32_t* spirv, size_t spirv_bytes, const Features& f, bool weighted,
                                        const RenderOptions& o) {
  const std::vector<SpecConstant> spec = {{ri::SPEC_FRONT_OCCLUSION, f.front_occlusion ? 1u : 0u},
                                          {ri::SPEC_TEXTURES, f.textures ? 1u : 0u},
                                          {ri::SPEC_ROTATE, o.rotate ? 1u : 0u},
                                          {ri::SPEC_STACK_SIZE, std::max(2u, f.stack_size)},
                                          {ri::SPEC_WEIGHTED, weighted ? 1u : 0u},
                                          {ri::SPEC_SAMPLE_COUNT, weighted ? 0u : o.sample_count}};
  auto& cached = pipelines_[{spirv, spec}];
  if (!cached)
    cached = std::make_unique<ComputePipeline>(device_, spirv, spirv_bytes, ri::BINDING_COUNT, sizeof(Push), spec);
  return *cached;
}

RenderResult Renderer::run(const uint32_t* spirv, size_t spirv_bytes, uint32_t n, const Buffer& table_buffer,
                           const Buffer& quadrature, bool weighted, const RenderOptions& o) {
  if (o.width == 0 || o.height == 0 || o.width > 16384 || o.height > 16384)
    throw std::invalid_argument("image size must be 1..16384 pixels per side");
  RenderResult result;
  const float aspect = float(o.width) / float(o.height);
  result.camera = o.camera ? *o.camera : default_camera(aspect);
  result.features = o.features ? *o.features : features();

  const size_t pixels = size_t(o.width) * o.height;
  Buffer out(device_, pixels * 16);
  Buffer counts(device_, pixels * 16);  // (visibility rays, texture fetches, loop iterations, 0) per pixel
  ComputePipeline& pipeline = pipeline_for(spirv, spirv_bytes, result.features, weighted, o);
  pipeline.bind({{ri::BINDING_PIXELS, &out},
                 {ri::BINDING_NODES, buffers_->nodes.get()},
                 {ri::BINDING_TRIS, buffers_->tris.get()},
                 {ri::BINDING_ATTRS, buffers_->attrs.get()},
                 {ri::BINDING_MATERIALS, buffers_->materials.get()},
                 {ri::BINDING_TEXELS, buffers_->texels.get()},
                 {ri::BINDING_ENV, buffers_->env.get()},
                 {ri::BINDING_TABLE, &table_buffer},
                 {ri::BINDING_COUNTS, &counts},
                 {ri::BINDING_QUADRATURE, &quadrature}});

  Push push{};
  set_camera(push, result.camera, aspect);
  push.ray_offset = ray_offset_;
  push.env_intensity = o.env_intensity;
  push.width = o.width;
  push.height = o.height;
  push.env_width = env_width_;
  push.env_height = env_height_;
  push.seed = o.seed;

  uint32_t chunk = o.samples_per_dispatch;
  // Few directions per dispatch: lavapipe silently ends an invocation's loops after 65535
  // iterations in all (traversal steps included), which 4096 directions at 64 x 64 exceeded.
  if (chunk == 0)
    chunk = uint32_t(std::clamp<size_t>((size_t(1) << 24) / pixels, 1, std::min(std::max(n, 1u), kMaxChunk)));
  const uint32_t groups = ((o.width + ri::TILE - 1) / ri::TILE) * ((o.height + ri::TILE - 1) / ri::TILE);
  Commands cmd(device_);
  Timestamps ts(device_, 2);
  const uint32_t first = weighted ? 0u : o.first_sample, end = first + n;
  for (uint32_t begin = first; begin < end || begin == first; begin += chunk) {
    push.sample_begin = begin;
    push.sample_end = std::min(end, begin + chunk);
    push.flags = (begin == first ? ri::FLAG_FIRST_DISPATCH : 0u) | (o.global_rotation ? ri::FLAG_GLOBAL_ROTATION : 0u);
    VkCommandBuffer cb = cmd.begin();
    ts.reset(cb);
    ts.write(cb, 0);
    cmd.dispatch(pipeline, groups, &push);
    ts.write(cb, 1);
    cmd.submit_and_wait();
    result.device_seconds += ts.seconds_between(0, 1);
    ++result.dispatches;
    if (n == 0) break;
  }
  read_back(out, counts, o, chunk, result);
  return result;
}

}  // namespace sbn::render
