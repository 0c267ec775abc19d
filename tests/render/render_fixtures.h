#pragma once
// Helpers of the render tests: scratch directories and small scenes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "render/scene.h"
#include "support/scratch_dir.h"

namespace sbn::render::test {

// A fresh directory per test (support/scratch_dir.h), removed afterwards unless the test
// failed; `/` gives a path string, as the render functions take.
class Scratch : public sbn::test::ScratchDir {
 public:
  Scratch() : ScratchDir("sbn-render") {}
  std::string operator/(const std::string& name) const { return (path() / name).string(); }
};

inline std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

inline void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

// One sphere of radius r at c, a single material of colour `albedo`.
inline Scene sphere_scene(glm::vec3 c, float r, float albedo, uint32_t segments = 64, uint32_t rings = 32) {
  Scene s;
  uint32_t m = s.add_material({glm::vec4(albedo, albedo, albedo, 1.0f), -1});
  add_uv_sphere(s, glm::scale(glm::translate(glm::mat4(1.0f), c), glm::vec3(r)), m, segments, rings);
  return s;
}

// The triangles of `s` all of whose corners satisfy keep(p).
template <class Keep>
Scene filtered(const Scene& s, Keep keep) {
  Scene out;
  out.materials = s.materials;
  out.textures = s.textures;
  for (size_t t = 0; t < s.triangle_count(); ++t)
    if (keep(s.positions[3 * t]) && keep(s.positions[3 * t + 1]) && keep(s.positions[3 * t + 2]))
      out.add_triangle(&s.positions[3 * t], &s.normals[3 * t], &s.uvs[3 * t], s.material[t]);
  return out;
}

// Open surfaces for the specialisation tests (docs/rendering.md): the lower half of a unit
// sphere (a bowl, rim at y = 0), a cylinder without caps (r 1, y in [0, 1]), and two quads
// facing each other (y = 0 facing up, y = 1 facing down).
inline Scene bowl_scene(uint32_t segments = 32, uint32_t rings = 16) {
  Scene s = sphere_scene(glm::vec3(0.0f), 1.0f, 0.8f, segments, rings);
  return filtered(s, [](const glm::vec3& p) { return p.y <= 1e-6f; });
}
inline Scene open_cylinder_scene(uint32_t segments = 32) {
  Scene s;
  uint32_t m = s.add_material({glm::vec4(0.7f, 0.6f, 0.5f, 1.0f), -1});
  add_cylinder(s, glm::mat4(1.0f), m, segments);
  // The caps are the triangles with a corner on the axis.
  return filtered(s, [](const glm::vec3& p) { return p.x * p.x + p.z * p.z > 0.5f; });
}
inline Scene facing_quads_scene() {
  Scene s;
  uint32_t m = s.add_material({glm::vec4(0.8f), -1});
  add_ground(s, glm::mat4(1.0f), m, 1.0f);
  add_ground(
      s,
      glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(0, 1, 0)), std::numbers::pi_v<float>, glm::vec3(1, 0, 0)),
      m, 1.0f);
  return s;
}

}  // namespace sbn::render::test
