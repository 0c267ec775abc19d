// Scenes: glTF written and read back (.gltf and .glb), the shipped files are the
// generator's output, loader errors, the BVH against brute force, the scene features.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "render/bvh.h"
#include "render/features.h"
#include "render/gltf.h"
#include "render/render_fixtures.h"
#include "render/scene.h"

namespace sbn::render::test {
namespace {

void expect_same_scene(const Scene& a, const Scene& b, float tol) {
  ASSERT_EQ(a.triangle_count(), b.triangle_count());
  // write_gltf groups triangles by material within each part; compare as multisets by
  // sorting triangle keys would be heavy, so compare per material in order.
  std::vector<size_t> ia, ib;
  for (uint32_t m = 0; m < std::max(a.materials.size(), b.materials.size()); ++m) {
    for (size_t t = 0; t < a.triangle_count(); ++t)
      if (a.material[t] == m) ia.push_back(t);
    for (size_t t = 0; t < b.triangle_count(); ++t)
      if (b.material[t] == m) ib.push_back(t);
  }
  ASSERT_EQ(ia.size(), ib.size());
  for (size_t k = 0; k < ia.size(); ++k)
    for (int c = 0; c < 3; ++c) {
      ASSERT_LT(glm::length(a.positions[3 * ia[k] + c] - b.positions[3 * ib[k] + c]), tol) << "triangle " << k;
      ASSERT_LT(glm::length(a.normals[3 * ia[k] + c] - b.normals[3 * ib[k] + c]), 1e-5f) << "triangle " << k;
      if (a.materials[a.material[ia[k]]].texture >= 0) {  // the loader reads uvs only where a texture needs them
        ASSERT_LT(glm::length(a.uvs[3 * ia[k] + c] - b.uvs[3 * ib[k] + c]), 1e-6f) << "triangle " << k;
      }
    }
  ASSERT_EQ(a.materials.size(), b.materials.size());
  for (size_t m = 0; m < a.materials.size(); ++m) {
    EXPECT_LT(glm::length(a.materials[m].base_color - b.materials[m].base_color), 1e-6f);
    EXPECT_EQ(a.materials[m].texture, b.materials[m].texture);
  }
  ASSERT_EQ(a.textures.size(), b.textures.size());
  for (size_t t = 0; t < a.textures.size(); ++t) {
    EXPECT_EQ(a.textures[t].width, b.textures[t].width);
    EXPECT_EQ(a.textures[t].rgba8, b.textures[t].rgba8);
  }
  ASSERT_EQ(a.camera.has_value(), b.camera.has_value());
  if (a.camera) {
    EXPECT_LT(glm::length(a.camera->position - b.camera->position), 1e-5f);
    EXPECT_LT(glm::length(a.camera->forward - b.camera->forward), 1e-5f);
    EXPECT_NEAR(a.camera->yfov, b.camera->yfov, 1e-6f);
  }
}

TEST(Gltf, ShippedSceneIsTheGeneratorsOutput) {
  Scratch dir;
  write_gltf(demo_scene_parts(), dir / "shadows.gltf");
  for (const char* f : {"shadows.gltf", "shadows.bin", "shadows_texture0.png"})
    EXPECT_EQ(read_bytes(dir / f), read_bytes(std::string(SBN_SCENES_DIR) + "/" + f))
        << f << " differs: regenerate with build/src/sbn-make-scene --out scenes/shadows.gltf";
}

TEST(Gltf, ShippedSceneLoadsWithTransformsTextureAndCamera) {
  Scene s = load_gltf(std::string(SBN_SCENES_DIR) + "/shadows.gltf");
  expect_same_scene(demo_scene(), s, 1e-5f);
  EXPECT_EQ(s.textures.size(), 1u);
  EXPECT_TRUE(s.camera.has_value());
  Features f = scene_features(s, build_bvh(s));
  EXPECT_TRUE(f.front_occlusion);
  EXPECT_TRUE(f.textures);
}

TEST(Gltf, GlbGivesTheSameSceneAsGltf) {
  Scratch dir;
  write_gltf(demo_scene_parts(), dir / "scene.glb");
  expect_same_scene(demo_scene(), load_gltf(dir / "scene.glb"), 1e-5f);
}

TEST(Gltf, SceneWithoutCameraHasNone) {
  Scratch dir;
  SceneParts p = demo_scene_parts();
  p.camera.reset();
  write_gltf(p, dir / "nocam.gltf");
  Scene s = load_gltf(dir / "nocam.gltf");
  EXPECT_FALSE(s.camera.has_value());
  // Automatic framing: every corner of the bounds is in front of the camera and inside the view.
  Camera c = frame_scene(s, 1.0f);
  Bounds b = scene_bounds(s);
  glm::vec3 right = glm::normalize(glm::cross(c.forward, c.up)), up = glm::cross(right, c.forward);
  for (int k = 0; k < 8; ++k) {
    glm::vec3 p3((k & 1) ? b.hi.x : b.lo.x, (k & 2) ? b.hi.y : b.lo.y, (k & 4) ? b.hi.z : b.lo.z);
    glm::vec3 d = p3 - c.position;
    float z = glm::dot(d, c.forward);
    ASSERT_GT(z, 0.0f);
    EXPECT_LT(std::abs(glm::dot(d, right)) / z, std::tan(0.5f * c.yfov) * 1.0001f);
    EXPECT_LT(std::abs(glm::dot(d, up)) / z, std::tan(0.5f * c.yfov) * 1.0001f);
  }
}

TEST(Gltf, MirroringTransformKeepsOutwardWinding) {
  Scene local;
  uint32_t m = local.add_material({});
  add_box(local, glm::mat4(1.0f), m);
  Scene out;
  append_transformed(out, local, glm::scale(glm::mat4(1.0f), glm::vec3(-1.0f, 1.0f, 1.0f)));
  EXPECT_TRUE(scene_is_convex(out));  // inward winding would put every vertex in front
  for (size_t t = 0; t < out.triangle_count(); ++t) {
    glm::vec3 n =
        glm::cross(out.positions[3 * t + 1] - out.positions[3 * t], out.positions[3 * t + 2] - out.positions[3 * t]);
    EXPECT_GT(glm::dot(n, out.normals[3 * t]), 0.0f);
  }
}

void expect_load_error(const std::string& path, const std::string& part) {
  try {
    load_gltf(path);
    ADD_FAILURE() << path << " loaded";
  } catch (const std::runtime_error& e) {
    std::string m = e.what();
    EXPECT_NE(m.find(part), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
}

TEST(Gltf, BadFilesGiveOneLineErrors) {
  Scratch dir;
  expect_load_error(dir / "missing.gltf", "cannot open file");
  write_bytes(dir / "junk.gltf", "{ not json");
  expect_load_error(dir / "junk.gltf", "not a readable glTF file");
  write_bytes(dir / "junk.glb", "glTF but not really");
  expect_load_error(dir / "junk.glb", "not a readable glTF file");
  write_gltf(demo_scene_parts(), dir / "s.gltf");
  std::filesystem::remove(dir / "s.bin");
  expect_load_error(dir / "s.gltf", "not a readable glTF file");
  write_bytes(dir / "empty.gltf", R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": []}], "scene": 0})");
  expect_load_error(dir / "empty.gltf", "no triangles");
}

TEST(Bvh, ClosestHitMatchesBruteForce) {
  Scene s = demo_scene();
  Bvh bvh = build_bvh(s);
  EXPECT_GT(bvh.depth, 3u);
  EXPECT_LT(bvh.depth, 40u);
  // Every triangle is in exactly one leaf.
  std::vector<int> seen(s.triangle_count(), 0);
  for (const BvhNode& n : bvh.nodes)
    for (uint32_t k = 0; k < n.count; ++k) ++seen[bvh.order[n.index + k]];
  for (int c : seen) ASSERT_EQ(c, 1);
  uint32_t state = 12345, hits = 0, ties = 0;
  auto u = [&] { return float((state = state * 1664525u + 1013904223u) >> 8) / 16777216.0f; };
  for (int i = 0; i < 3000; ++i) {
    Ray r{glm::vec3(6 * u() - 3, 2.5f * u() - 0.2f, 6 * u() - 3), glm::vec3(0.0f)};
    r.direction = glm::normalize(glm::vec3(2 * u() - 1, 2 * u() - 1, 2 * u() - 1));
    Hit a = intersect_bvh(s, bvh, r, 0.0f, 1e30f), b = intersect_all(s, r, 0.0f, 1e30f);
    ASSERT_EQ(a.hit, b.hit) << "ray " << i;
    if (a.hit) {
      ++hits;
      ASSERT_EQ(a.t, b.t) << "ray " << i;  // a tie (a shared edge) may name either triangle
      if (a.triangle != b.triangle) ++ties;
    }
  }
  EXPECT_GT(hits, 1000u);
  EXPECT_LT(ties, 5u);
}

TEST(Features, ConvexSceneNeedsNoOcclusionFromFrontFaces) {
  Scene sphere = sphere_scene(glm::vec3(0.0f), 1.0f, 0.8f, 24, 12);
  Features f = scene_features(sphere, build_bvh(sphere));
  EXPECT_FALSE(f.front_occlusion);
  EXPECT_FALSE(f.textures);

  Scene box;
  add_box(box, glm::mat4(1.0f), box.add_material({}));
  EXPECT_FALSE(scene_features(box, build_bvh(box)).front_occlusion);

  Scene plane;
  add_ground(plane, glm::mat4(1.0f), plane.add_material({glm::vec4(1.0f), 0}), 1.0f);
  plane.textures.push_back(checker_texture(8, 2));
  Features pf = scene_features(plane, build_bvh(plane));
  EXPECT_FALSE(pf.front_occlusion);
  EXPECT_TRUE(pf.textures);

  // An open bowl is convex too: from outside nothing lies in front of its faces (its inside,
  // seen from the back, is traced whatever the features say: render_test.cpp).
  EXPECT_FALSE(scene_features(bowl_scene(), build_bvh(bowl_scene())).front_occlusion);
}

// Where float rounding or a plane-less triangle could break the proof, occlusion stays on.
TEST(Features, SliversAndFarCoordinatesKeepOcclusion) {
  Scene sliver = sphere_scene(glm::vec3(0.0f), 1.0f, 0.8f, 16, 8);
  const glm::vec3 p[3] = {{0, -1, 0}, {1e-7f, -1, 0}, {0, -1, 1e-7f}}, n[3] = {{0, -1, 0}, {0, -1, 0}, {0, -1, 0}};
  const glm::vec2 uv[3] = {};
  sliver.add_triangle(p, n, uv, 0);
  EXPECT_TRUE(scene_features(sliver, build_bvh(sliver)).front_occlusion);
  Scene far = sphere_scene(glm::vec3(1e6f, 0, 0), 1.0f, 0.8f, 16, 8);
  EXPECT_TRUE(scene_features(far, build_bvh(far)).front_occlusion);
}

TEST(Features, SeveralObjectsOrNonConvexNeedOcclusion) {
  Scene two = sphere_scene(glm::vec3(-1.5f, 0, 0), 1.0f, 0.8f, 16, 8);
  add_uv_sphere(two, glm::translate(glm::mat4(1.0f), glm::vec3(1.5f, 0, 0)), 0, 16, 8);
  EXPECT_TRUE(scene_features(two, build_bvh(two)).front_occlusion);
  Scene torus;
  add_torus(torus, glm::mat4(1.0f), torus.add_material({}), 1.0f, 0.3f, 16, 8);
  EXPECT_TRUE(scene_features(torus, build_bvh(torus)).front_occlusion);
  Scene sphere_on_plane = sphere_scene(glm::vec3(0, 1, 0), 1.0f, 0.8f, 16, 8);
  add_ground(sphere_on_plane, glm::scale(glm::mat4(1.0f), glm::vec3(5.0f)), 0, 1.0f);
  EXPECT_TRUE(scene_features(sphere_on_plane, build_bvh(sphere_on_plane)).front_occlusion);
  EXPECT_TRUE(scene_features(facing_quads_scene(), build_bvh(facing_quads_scene())).front_occlusion);
}

}  // namespace
}  // namespace sbn::render::test
