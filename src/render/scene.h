#pragma once
// What the renderer draws: a world-space triangle soup with per-corner normals and texture
// coordinates, materials (base colour factor and texture), and an optional camera.
// glTF files become this (gltf.h); tests and the scene generator build it directly.
#include <cstdint>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <optional>
#include <string>
#include <vector>

namespace sbn::render {

// 8-bit RGBA texels as stored in the file (sRGB-encoded colour; the shader decodes).
struct Texture {
  uint32_t width = 0, height = 0;
  std::vector<uint32_t> rgba8;            // width * height, R in the low byte
  bool clamp_s = false, clamp_t = false;  // glTF wrap modes: false = REPEAT (the default)
};

struct Material {
  glm::vec4 base_color{1.0f};  // linear, glTF baseColorFactor
  int texture = -1;            // index into Scene::textures, or -1
};

struct Camera {
  glm::vec3 position{0.0f}, forward{0.0f, 0.0f, -1.0f}, up{0.0f, 1.0f, 0.0f};
  float yfov = 0.7f;  // vertical field of view in radians
};

struct Scene {
  // Three entries per triangle, in world space; corners are counter-clockwise seen from
  // the side the geometric normal points to (glTF winding).
  std::vector<glm::vec3> positions, normals;
  std::vector<glm::vec2> uvs;
  std::vector<uint32_t> material;  // one per triangle
  std::vector<Material> materials;
  std::vector<Texture> textures;
  std::optional<Camera> camera;  // from the file; absent means "frame automatically"

  size_t triangle_count() const { return material.size(); }
  // Appends one triangle (normals/uvs per corner).
  void add_triangle(const glm::vec3 p[3], const glm::vec3 n[3], const glm::vec2 uv[3], uint32_t mat);
  uint32_t add_material(const Material& m);
};

struct Bounds {
  glm::vec3 lo{0.0f}, hi{0.0f};
};
Bounds scene_bounds(const Scene& scene);

// A camera that looks at the centre of the scene's bounds from above and to the side and
// fits its bounding sphere into the view (aspect = width / height).
Camera frame_scene(const Scene& scene, float aspect);

// Procedural meshes (closed, outward-facing, smooth normals where the surface is smooth),
// transformed by `xf`. Used by the shipped scene's generator and by the tests.
void add_uv_sphere(Scene& s, const glm::mat4& xf, uint32_t material, uint32_t segments, uint32_t rings);
void add_box(Scene& s, const glm::mat4& xf, uint32_t material);  // the cube [-1,1]^3
void add_torus(Scene& s, const glm::mat4& xf, uint32_t material, float major, float minor, uint32_t segments,
               uint32_t sides);
void add_cylinder(Scene& s, const glm::mat4& xf, uint32_t material, uint32_t segments);  // r 1, y in [0,1]
// The square [-1,1]^2 in the xz plane facing +y; uv runs 0..uv_repeat across it.
void add_ground(Scene& s, const glm::mat4& xf, uint32_t material, float uv_repeat);

// A scene kept the way glTF stores it: local-space meshes under node transforms. A part's
// `mesh` holds only geometry (its material indices refer to SceneParts::materials).
struct ScenePart {
  std::string name;
  Scene mesh;
  glm::vec3 translation{0.0f};
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};  // w, x, y, z
  glm::vec3 scale{1.0f};
  glm::mat4 matrix() const;  // T * R * S, as glTF composes them
};
struct SceneParts {
  std::vector<ScenePart> parts;
  std::vector<Material> materials;
  std::vector<Texture> textures;
  std::optional<Camera> camera;
};
// World-space soup: positions by the node matrix, normals by its inverse transpose; a
// mirroring matrix (negative determinant) reverses the winding so it stays outward.
Scene flatten(const SceneParts& parts);

// The shipped demo scene (scenes/shadows.gltf is this, written by sbn-make-scene): a
// textured ground plane with a sphere, a box, a torus and a column that shadow each other.
SceneParts demo_scene_parts();
inline Scene demo_scene() { return flatten(demo_scene_parts()); }
// Appends in's triangles to out, transformed by m (normals by its inverse transpose,
// winding reversed when m mirrors). Materials indices are copied unchanged.
void append_transformed(Scene& out, const Scene& in, const glm::mat4& m);
// A checkerboard texture (two sRGB grey levels) of size x size texels, `cells` per side.
Texture checker_texture(uint32_t size, uint32_t cells);

}  // namespace sbn::render
