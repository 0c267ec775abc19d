// The renderer on lavapipe (validation on): the analytic sphere, specialised pipelines
// against the full one, the const-array and storage-buffer table paths, rotations, and
// every built table variant.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <set>
#include <string>

#include "render/bvh.h"
#include "render/reference.h"
#include "render/render_fixtures.h"
#include "render/renderer.h"
#include "render/sky.h"
#include "render/variants.h"
#include "sets/named_sets.h"
#include "shaders/render/render_interface.h"
#include "support/push_block_offsets.h"
#include "support/vulkan_test.h"
#include "tables/table_header.h"
#include "tables/table_loader.h"

namespace sbn::render::test {
namespace {

Image constant_env(float value) {
  Image e(16, 8);
  std::fill(e.data.begin(), e.data.end(), value);
  return e;
}

Image small_sky() {
  SkyParams p;
  p.width = 64;
  p.height = 32;
  return procedural_sky(p);
}

Camera looking_at_origin(float distance) {
  Camera c;
  c.position = glm::vec3(0.3f, 0.5f, distance);
  c.forward = glm::normalize(-c.position);
  c.up = glm::vec3(0, 1, 0);
  c.yfov = 0.6f;
  return c;
}

// Which pixels see the scene: the shader's camera rays, traced on the CPU.
std::vector<bool> hit_mask(const Scene& s, const Bvh& bvh, const Camera& c, uint32_t w, uint32_t h) {
  glm::vec3 fw = glm::normalize(c.forward), right = glm::normalize(glm::cross(fw, c.up)), up = glm::cross(right, fw);
  float th = std::tan(0.5f * c.yfov), aspect = float(w) / float(h);
  std::vector<bool> mask(size_t(w) * h);
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) {
      float nx = (x + 0.5f) / w * 2 - 1, ny = (y + 0.5f) / h * 2 - 1;
      Ray r{c.position, glm::normalize(fw + nx * right * th * aspect - ny * up * th)};
      mask[size_t(y) * w + x] = intersect_bvh(s, bvh, r, 0.0f, 1e30f).hit;
    }
  return mask;
}

double max_difference(const Image& a, const Image& b) {
  double d = 0.0;
  for (size_t i = 0; i < a.data.size(); ++i)
    d = std::max(d, std::abs(double(a.data[i]) - b.data[i]) / std::max(1.0, std::abs(double(b.data[i]))));
  return d;
}

class Render : public sbn::test::VulkanTest {};

// A white-ish sphere (albedo 0.8) under a constant environment of radiance 1: every visible
// point integrates albedo/pi * integral of max(0, n.w) over the sphere = albedo/pi * pi = 0.8.
// The host's push block (render_interface.h) has the offsets every compiled variant reads.
TEST(RenderPush, HasTheOffsetsEveryVariantReads) {
  using P = render_interface::RenderPush;
  const std::vector<uint32_t> host = {offsetof(P, eye),           offsetof(P, ray_offset),   offsetof(P, forward),
                                      offsetof(P, env_intensity), offsetof(P, right),        offsetof(P, up),
                                      offsetof(P, width),         offsetof(P, height),       offsetof(P, env_width),
                                      offsetof(P, env_height),    offsetof(P, sample_begin), offsetof(P, sample_end),
                                      offsetof(P, seed),          offsetof(P, flags)};
  ASSERT_FALSE(table_variants().empty());
  for (const TableVariant& v : table_variants())
    EXPECT_EQ(sbn::test::push_block_offsets(v.spirv, v.spirv_bytes), host) << v.name;
}

// The view of the analytic cases: 40 x 40 pixels from 4 units away.
RenderOptions analytic_sphere_view() {
  RenderOptions o;
  o.width = o.height = 40;
  o.camera = looking_at_origin(4.0f);
  return o;
}

TEST_F(Render, SphereUnderConstantEnvironmentIntegratesToTheAnalyticValue) {
  Scene s = sphere_scene(glm::vec3(0.0f), 1.0f, 0.8f);
  Renderer r(device(), s, constant_env(1.0f));
  RenderOptions o = analytic_sphere_view();
  auto mask = hit_mask(s, r.bvh(), *o.camera, o.width, o.height);
  struct Case {
    const char* set;
    uint32_t n;
    double mean_tol, max_tol;
  } cases[] = {{"fibonacci", 8192, 1e-3, 3e-3}, {"sbn", 64, 0.01, 0.04}, {"fibonacci", 64, 0.01, 0.04}};
  for (const Case& c : cases) {
    RenderResult res = r.render(find_variant(c.set, c.n), o);
    EXPECT_FALSE(res.features.front_occlusion);
    double sum = 0.0, worst = 0.0;
    size_t hits = 0;
    for (size_t p = 0; p < mask.size(); ++p)
      for (int k = 0; k < 3; ++k) {
        float v = res.image.data[3 * p + size_t(k)];
        if (!mask[p]) {
          ASSERT_EQ(v, 1.0f) << "background pixel " << p;  // the environment itself
          continue;
        }
        sum += v;
        worst = std::max(worst, std::abs(v - 0.8));
        ++hits;
      }
    ASSERT_GT(hits, 300u);
    double mean = sum / double(hits);
    EXPECT_NEAR(mean, 0.8, 0.8 * c.mean_tol) << c.set << " " << c.n;
    EXPECT_LT(worst, 0.8 * c.max_tol) << c.set << " " << c.n;
    std::printf("[ analytic ] %s N=%u: mean %.6f (want 0.8), max |error| %.2e\n", c.set, c.n, mean, worst);
  }
}

// The progressive table renders any sample count K from one table: the first K points with
// weight 4 pi / K. On the analytic sphere the error falls as K grows, and K = N is the
// table's own render bit for bit.
TEST_F(Render, ProgressiveTableRendersAnySampleCount) {
  Scene s = sphere_scene(glm::vec3(0.0f), 1.0f, 0.8f);
  Renderer r(device(), s, constant_env(1.0f));
  RenderOptions o = analytic_sphere_view();
  auto mask = hit_mask(s, r.bvh(), *o.camera, o.width, o.height);
  const TableVariant& v = find_variant("sbn-progressive", 100);
  ASSERT_TRUE(v.progressive);
  EXPECT_EQ(&find_variant("sbn-progressive", 4096), &v);
  struct Case {
    uint32_t k;
    double mean_tol, max_tol;  // relative to 0.8; measured values are printed
  } cases[] = {{16, 0.05, 0.2}, {100, 0.025, 0.06}, {1000, 4e-3, 8e-3}, {4096, 2e-3, 3e-3}};
  double previous_worst = 1e9;
  for (const Case& c : cases) {
    o.sample_count = c.k;
    RenderResult res = r.render(v, o);
    double sum = 0.0, worst = 0.0;
    size_t hits = 0;
    for (size_t p = 0; p < mask.size(); ++p)
      for (int ch = 0; ch < 3; ++ch)
        if (mask[p]) {
          float x = res.image.data[3 * p + size_t(ch)];
          sum += x, worst = std::max(worst, std::abs(x - 0.8)), ++hits;
        }
    ASSERT_GT(hits, 300u);
    double mean = sum / double(hits);
    std::printf("[ progressive ] K=%u: mean %.6f (want 0.8), max |error| %.2e\n", c.k, mean, worst);
    EXPECT_NEAR(mean, 0.8, 0.8 * c.mean_tol) << "K = " << c.k;
    EXPECT_LT(worst, 0.8 * c.max_tol) << "K = " << c.k;
    EXPECT_LT(worst, previous_worst) << "K = " << c.k;
    previous_worst = worst;
    if (c.k == v.n) {
      o.sample_count = 0;
      EXPECT_EQ(r.render(v, o).image.data, res.image.data);
    }
  }
  o.sample_count = v.n + 1;
  EXPECT_THROW(r.render(v, o), std::invalid_argument);
  EXPECT_THROW(find_variant("sbn-progressive", v.n + 1), std::invalid_argument);
}

// A single convex object seen from outside cannot shadow itself: the scene's pipeline
// traces no visibility ray and fetches no texture, and renders what the full pipeline
// renders, bit for bit.
TEST_F(Render, ConvexSceneGetsPipelineWithoutVisibilityRaysAndTheSameImage) {
  Scene s = sphere_scene(glm::vec3(0.0f), 1.0f, 0.7f, 24, 12);
  Renderer r(device(), s, small_sky());
  RenderOptions o;
  o.width = o.height = 32;
  o.camera = looking_at_origin(3.5f);
  const TableVariant& v = find_variant("sbn", 64);
  RenderResult spec = r.render(v, o);
  EXPECT_FALSE(spec.features.front_occlusion);
  EXPECT_FALSE(spec.features.textures);
  EXPECT_EQ(spec.visibility_rays, 0u);
  EXPECT_EQ(spec.texture_fetches, 0u);
  o.features = full_features(r.bvh());
  RenderResult full = r.render(v, o);
  EXPECT_TRUE(full.features.front_occlusion);
  EXPECT_GT(full.visibility_rays, 10000u);
  EXPECT_EQ(spec.image.data, full.image.data);
}

// Open surfaces, whose insides are seen from the back and shadow themselves: from every
// camera the specialised pipeline gives the full pipeline's image bit for bit. Where the
// inside is in view it traces rays (the earlier rule traced none and lost the
// bowl's shadow on its own wall), and fewer than the full pipeline where outsides are.
TEST_F(Render, OpenSurfacesRenderBitForBitAsTheFullPipeline) {
  struct View {
    const char* what;
    glm::vec3 eye, at;
    bool sees_inside, sees_outside;
  };
  struct Case {
    const char* name;
    Scene scene;
    std::vector<View> views;
    bool convex;
  } cases[] = {
      {"bowl",
       bowl_scene(),
       {{"above the rim, looking in", {0.3f, 1.6f, 0.5f}, {0, -0.5f, 0}, true, false},
        {"beside, looking at the rim", {2.8f, 0.6f, 0.4f}, {0, -0.3f, 0}, true, true},
        {"below, outside", {0.8f, -3.0f, 1.0f}, {0, -0.5f, 0}, false, true},
        {"inside", {0.1f, -0.4f, 0.2f}, {0, -1, 0}, true, false}},
       true},
      {"cylinder without caps",
       open_cylinder_scene(),
       {{"above, looking in", {0.8f, 3.0f, 1.2f}, {0, 0.3f, 0}, true, true},
        {"beside", {3.5f, 0.5f, 0.5f}, {0, 0.5f, 0}, false, true},
        {"inside", {0.2f, 0.5f, 0.1f}, {1, 0.3f, 0}, true, false}},
       true},
      {"two facing quads",
       facing_quads_scene(),
       {{"between them", {0.0f, 0.5f, 2.5f}, {0, 0.5f, 0}, true, true},
        {"above", {0.5f, 3.0f, 1.5f}, {0, 0.5f, 0}, true, true}},
       false},
  };
  const TableVariant& v = find_variant("sbn", 64);
  for (const Case& c : cases) {
    Renderer r(device(), c.scene, small_sky());
    for (const View& view : c.views) {
      SCOPED_TRACE(std::string(c.name) + ", " + view.what);
      RenderOptions o;
      o.width = o.height = 32;
      Camera cam;
      cam.position = view.eye;
      cam.forward = glm::normalize(view.at - view.eye);
      cam.up = std::abs(cam.forward.y) > 0.9f ? glm::vec3(0, 0, -1) : glm::vec3(0, 1, 0);
      cam.yfov = 1.0f;
      o.camera = cam;
      RenderResult spec = r.render(v, o);
      EXPECT_EQ(spec.features.front_occlusion, !c.convex);
      o.features = full_features(r.bvh());
      RenderResult full = r.render(v, o);
      ASSERT_GT(full.visibility_rays, 0u);
      EXPECT_EQ(spec.image.data, full.image.data);
      if (view.sees_inside) {
        EXPECT_GT(spec.visibility_rays, 0u);
      }
      if (c.convex && view.sees_outside) {
        EXPECT_LT(spec.visibility_rays, full.visibility_rays);
      }
      if (c.convex && !view.sees_inside) {
        EXPECT_EQ(spec.visibility_rays, 0u);
      }
    }
  }
}

// The shader counts per pixel; the host sums in 64 bits. A plane under a table: every pixel
// on it traces exactly the table's directions above the plane, which is checked here. (A
// 32-bit counter wrapped at about 1030 x 1030 pixels for a reference; per pixel the count
// is at most N, so nothing wraps.)
TEST_F(Render, VisibilityRaysAreCountedExactly) {
  Scene s;
  add_ground(s, glm::scale(glm::mat4(1.0f), glm::vec3(2.0f)), s.add_material({glm::vec4(0.5f), -1}), 1.0f);
  Renderer r(device(), s, small_sky());
  RenderOptions o;
  o.width = 40;
  o.height = 30;
  Camera cam;
  cam.position = glm::vec3(0.2f, 2.5f, 3.0f);
  cam.forward = glm::normalize(-cam.position);
  o.camera = cam;
  o.features = full_features(r.bvh());
  for (const TableVariant* v : {&find_variant("fibonacci", 64), &find_variant("fibonacci", 8192)}) {
    uint64_t above = 0;
    for (uint32_t k = 0; k < v->n; ++k) above += v->xyz[3 * k + 1] > 0.0f;
    auto mask = hit_mask(s, r.bvh(), cam, o.width, o.height);
    uint64_t hits = std::count(mask.begin(), mask.end(), true);
    ASSERT_GT(hits, 200u);
    o.samples_per_dispatch = 7;  // counts accumulate over the dispatches too
    RenderResult res = r.render(*v, o);
    EXPECT_EQ(res.visibility_rays, hits * above) << v->name;
    EXPECT_EQ(res.texture_fetches, 0u);
  }
}

// No textures anywhere: the texture code is specialised away, with the same image.
TEST_F(Render, UntexturedSceneGetsPipelineWithoutTexturesAndTheSameImage) {
  Scene s = sphere_scene(glm::vec3(-0.6f, 0.5f, 0.0f), 0.5f, 0.7f, 24, 12);
  add_box(s, glm::scale(glm::translate(glm::mat4(1.0f), glm::vec3(0.6f, 0.3f, 0.2f)), glm::vec3(0.3f)), 0);
  uint32_t grey = s.add_material({glm::vec4(0.5f, 0.45f, 0.4f, 1.0f), -1});
  add_ground(s, glm::scale(glm::mat4(1.0f), glm::vec3(3.0f)), grey, 1.0f);
  Renderer r(device(), s, small_sky());
  RenderOptions o;
  o.width = o.height = 32;
  o.camera = looking_at_origin(4.0f);
  const TableVariant& v = find_variant("fibonacci", 32);
  RenderResult spec = r.render(v, o);
  EXPECT_TRUE(spec.features.front_occlusion);
  EXPECT_FALSE(spec.features.textures);
  EXPECT_GT(spec.visibility_rays, 0u);
  o.features = full_features(r.bvh());
  RenderResult full = r.render(v, o);
  EXPECT_TRUE(full.features.textures);
  EXPECT_EQ(full.visibility_rays, spec.visibility_rays);
  EXPECT_EQ(spec.image.data, full.image.data);
}

TEST_F(Render, DemoSceneUsesOcclusionAndTextures) {
  Scene s = demo_scene();
  Renderer r(device(), s, small_sky());
  RenderOptions o;
  o.width = o.height = 24;
  RenderResult res = r.render(find_variant("sbn", 32), o);
  EXPECT_TRUE(res.features.front_occlusion);
  EXPECT_TRUE(res.features.textures);
  EXPECT_GT(res.visibility_rays, 0u);
  EXPECT_GT(res.texture_fetches, 0u);
  EXPECT_EQ(res.features.stack_size, r.bvh().depth + 1);
}

// render.cmake names the table files itself (sbn_table_name) and leaves the const-array
// cut-off to the headers: both must follow the table writer's rules.
TEST(Variants, FollowTheTableWritersNameRuleAndCutOff) {
  for (const TableVariant& v : table_variants()) {
    // The set "sbn-progressive" is the baker's progressive tables, sbn_progressive_NNNN.
    const std::string stem = v.progressive ? "sbn_progressive" : v.set;
    const std::string table = sbn::table_name(stem, v.n), name = v.name, header = v.header, file = "/" + table + ".h";
    const bool forced = name == table + "_buffer";
    EXPECT_TRUE(name == table || forced) << name;
    EXPECT_TRUE(header.size() > file.size() && header.compare(header.size() - file.size(), file.size(), file) == 0)
        << header;
    EXPECT_EQ(v.in_buffer, forced || v.n > sbn::kConstArrayMaxN) << name;
  }
}

// render.cmake reads the rendered sets from src/sets/named_sets.def: every one of them is
// built at the sizes the SBN tables are, and no other peer set is built.
TEST(Variants, EveryRenderedNamedSetIsBuiltAtEverySize) {
  std::set<uint32_t> sbn_sizes;
  std::set<std::pair<std::string, uint32_t>> built;
  for (const TableVariant& v : table_variants()) {
    if (std::string(v.set) == "sbn") sbn_sizes.insert(v.n);
    if (!v.progressive && std::string(v.set) != "sbn") built.emplace(v.set, v.n);
  }
  ASSERT_FALSE(sbn_sizes.empty());
  const std::vector<std::string> rendered = sbn::rendered_set_methods();
  ASSERT_FALSE(rendered.empty());
  for (const std::string& set : rendered)
    for (uint32_t n : sbn_sizes) EXPECT_TRUE(built.count({set, n})) << set << " " << n << " is not built";
  for (const auto& [set, n] : built)
    EXPECT_TRUE(std::find(rendered.begin(), rendered.end(), set) != rendered.end())
        << set << " " << n << " is built but not a rendered set of named_sets.def";
}

// The same table through the const array and through the storage buffer.
TEST_F(Render, StorageBufferPathMatchesConstArrayPath) {
  // The forced-buffer variant is built for the first of SBN_RENDER_SIZES.
  uint32_t n = 0;
  for (const TableVariant& v : table_variants())
    if (std::string(v.name).find("_buffer") != std::string::npos) n = v.n;
  ASSERT_GT(n, 0u);
  const TableVariant& a = find_variant("fibonacci", n);
  const TableVariant& b = find_variant("fibonacci", n, true);
  EXPECT_FALSE(a.in_buffer);
  EXPECT_TRUE(b.in_buffer);
  EXPECT_TRUE(find_variant("fibonacci", 8192).in_buffer);
  Scene s = demo_scene();
  Renderer r(device(), s, small_sky());
  RenderOptions o;
  o.width = o.height = 24;
  Image ia = r.render(a, o).image, ib = r.render(b, o).image;
  EXPECT_LE(max_difference(ia, ib), 1e-6);
}

TEST_F(Render, RotationIsSeededAndReproducible) {
  Scene s = sphere_scene(glm::vec3(0.0f), 1.0f, 0.7f, 24, 12);
  Renderer r(device(), s, small_sky());
  RenderOptions o;
  o.width = o.height = 24;
  o.camera = looking_at_origin(3.5f);
  const TableVariant& v = find_variant("sbn", 32);
  Image fixed = r.render(v, o).image;
  o.rotate = true;
  Image one = r.render(v, o).image, again = r.render(v, o).image;
  o.seed = 2;
  Image two = r.render(v, o).image;
  o.global_rotation = true;
  Image global = r.render(v, o).image;
  EXPECT_EQ(one.data, again.data);
  EXPECT_GT(max_difference(one, two), 1e-3);
  EXPECT_GT(max_difference(one, fixed), 1e-3);
  EXPECT_GT(max_difference(global, two), 1e-3);
}

TEST_F(Render, SplittingTheSamplesOverDispatchesOnlyRounds) {
  Scene s = demo_scene();
  Renderer r(device(), s, small_sky());
  RenderOptions o;
  o.width = o.height = 24;
  const TableVariant& v = find_variant("sbn", 64);
  RenderResult one = r.render(v, o);
  o.samples_per_dispatch = 5;
  RenderResult many = r.render(v, o);
  EXPECT_EQ(one.dispatches, 1u);
  EXPECT_EQ(many.dispatches, 13u);
  EXPECT_LE(max_difference(one.image, many.image), 1e-5);
  EXPECT_EQ(one.visibility_rays, many.visibility_rays);
}

// The reference quadrature under a constant environment: the analytic 0.8 everywhere, and
// the same image from two budgets (the cells split differently; the sum barely moves).
TEST_F(Render, ReferenceQuadratureIntegratesTheAnalyticValue) {
  Scene s = sphere_scene(glm::vec3(0.0f), 1.0f, 0.8f);
  Image env = constant_env(1.0f);
  Renderer r(device(), s, env);
  RenderOptions o = analytic_sphere_view();
  auto mask = hit_mask(s, r.bvh(), *o.camera, o.width, o.height);
  for (uint32_t k : {4096u, 16384u}) {
    QuadratureParams qp;
    qp.directions = k;
    Quadrature q = environment_quadrature(env, qp);
    RenderResult res = r.render(q, o);
    double sum = 0.0, worst = 0.0;
    size_t hits = 0;
    for (size_t p = 0; p < mask.size(); ++p) {
      if (!mask[p]) continue;
      float v = res.image.data[3 * p];
      sum += v;
      worst = std::max(worst, std::abs(v - 0.8));
      ++hits;
    }
    ASSERT_GT(hits, 300u);
    EXPECT_NEAR(sum / double(hits), 0.8, 0.8 * 1e-3) << k;
    EXPECT_LT(worst, 0.8 * 3e-3) << k;
    std::printf("[ reference ] %u cells (%u directions): mean %.6f (want 0.8), max |error| %.2e\n", k, q.size(),
                sum / double(hits), worst);
  }
  RenderOptions rotated = o;
  rotated.rotate = true;
  EXPECT_THROW(r.render(environment_quadrature(env, {}), rotated), std::invalid_argument);
}

// lavapipe ends all loops of an invocation after 65535 iterations in total, silently: with
// 4096 directions per dispatch a 64 x 64 image lost directions on 10% of its pixels. The
// renderer keeps dispatches small and refuses a dispatch that comes near the limit.
TEST_F(Render, DispatchesStayBelowTheDriversLoopLimit) {
  Scene s = demo_scene();
  Renderer r(device(), s, small_sky());
  RenderOptions o;
  o.width = o.height = 16;
  const TableVariant& v = find_variant("fibonacci", 8192);
  RenderResult res = r.render(v, o);
  EXPECT_GT(res.max_loop_iterations, 64u);
  EXPECT_LT(res.max_loop_iterations, 16384u);
  o.samples_per_dispatch = 4096;
  EXPECT_THROW(r.render(v, o), std::runtime_error);
}

// Every variant the build made renders the analytic sphere, and its points are the ones in
// the .bin beside the header it was compiled with (tables/ for SBN).
TEST_F(Render, EveryBuiltVariantRendersAndMatchesItsBin) {
  Scene s = sphere_scene(glm::vec3(0.0f), 1.0f, 0.8f, 24, 12);
  Renderer r(device(), s, constant_env(1.0f));
  RenderOptions o;
  o.width = o.height = 12;
  o.camera = looking_at_origin(3.0f);
  for (const TableVariant& v : table_variants()) {
    std::string bin = std::string(v.header).substr(0, std::string(v.header).size() - 2) + ".bin";
    TableLoad load = load_table(bin);
    ASSERT_TRUE(load.ok()) << bin << ": " << load.message;
    ASSERT_EQ(load.table.n, v.n) << v.name;
    ASSERT_EQ(0, std::memcmp(load.table.xyz.data(), v.xyz, size_t(v.n) * 12)) << v.name;
    if (v.n > 1024) continue;  // the reference is covered by the analytic test
    // A sanity check of the set's path only: 32 random or Hammersley points integrate one
    // cosine lobe to within about 20% (the tight checks are the analytic test above).
    Image img = r.render(v, o).image;
    float centre = img.at(6, 6, 0);
    EXPECT_NEAR(centre, 0.8f, 0.8f * 0.3f) << v.name;
  }
}

}  // namespace
}  // namespace sbn::render::test
