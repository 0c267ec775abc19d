#include "render/scene.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat3x3.hpp>
#include <limits>
#include <numbers>

namespace sbn::render {

namespace {

// An indexed mesh before it is transformed into the soup.
struct Mesh {
  std::vector<glm::vec3> p, n;
  std::vector<glm::vec2> uv;
  std::vector<uint32_t> idx;
  void vertex(glm::vec3 pos, glm::vec3 nor, glm::vec2 t) {
    p.push_back(pos);
    n.push_back(nor);
    uv.push_back(t);
  }
  void tri(uint32_t a, uint32_t b, uint32_t c) { idx.insert(idx.end(), {a, b, c}); }
};

void append(Scene& s, const Mesh& m, const glm::mat4& xf, uint32_t material) {
  glm::mat3 nxf = glm::transpose(glm::inverse(glm::mat3(xf)));
  for (size_t i = 0; i + 2 < m.idx.size(); i += 3) {
    glm::vec3 p[3], n[3];
    glm::vec2 uv[3];
    for (int k = 0; k < 3; ++k) {
      uint32_t v = m.idx[i + k];
      p[k] = glm::vec3(xf * glm::vec4(m.p[v], 1.0f));
      n[k] = glm::normalize(nxf * m.n[v]);
      uv[k] = m.uv[v];
    }
    // Degenerate triangles (sphere poles) are dropped: they have no normal.
    if (glm::length(glm::cross(p[1] - p[0], p[2] - p[0])) <= 0.0f) continue;
    s.add_triangle(p, n, uv, material);
  }
}

}  // namespace

void Scene::add_triangle(const glm::vec3 p[3], const glm::vec3 n[3], const glm::vec2 uv[3], uint32_t mat) {
  for (int k = 0; k < 3; ++k) {
    positions.push_back(p[k]);
    normals.push_back(n[k]);
    uvs.push_back(uv[k]);
  }
  material.push_back(mat);
}

uint32_t Scene::add_material(const Material& m) {
  materials.push_back(m);
  return uint32_t(materials.size() - 1);
}

Bounds scene_bounds(const Scene& scene) {
  Bounds b;
  if (scene.positions.empty()) return b;
  b.lo = glm::vec3(std::numeric_limits<float>::max());
  b.hi = -b.lo;
  for (const glm::vec3& p : scene.positions) {
    b.lo = glm::min(b.lo, p);
    b.hi = glm::max(b.hi, p);
  }
  return b;
}

Camera frame_scene(const Scene& scene, float aspect) {
  Bounds b = scene_bounds(scene);
  glm::vec3 centre = 0.5f * (b.lo + b.hi);
  float radius = std::max(0.5f * glm::length(b.hi - b.lo), 1e-6f);
  Camera c;
  c.yfov = 0.7f;  // about 40 degrees
  float half = 0.5f * c.yfov;
  if (aspect < 1.0f) half = std::atan(std::tan(half) * aspect);  // the narrower field decides
  float distance = 1.05f * radius / std::sin(half);
  glm::vec3 from = glm::normalize(glm::vec3(0.55f, 0.5f, 0.95f));
  c.position = centre + distance * from;
  c.forward = -from;
  c.up = glm::vec3(0.0f, 1.0f, 0.0f);
  return c;
}

void add_uv_sphere(Scene& s, const glm::mat4& xf, uint32_t material, uint32_t segments, uint32_t rings) {
  Mesh m;
  for (uint32_t r = 0; r <= rings; ++r) {
    float theta = std::numbers::pi_v<float> * float(r) / float(rings);
    // Exact poles: sin(float(pi)) is not 0, and near-coincident pole vertices would make
    // sliver triangles with meaningless normals.
    float st = (r == 0 || r == rings) ? 0.0f : std::sin(theta), ct = r == 0       ? 1.0f
                                                                     : r == rings ? -1.0f
                                                                                  : std::cos(theta);
    for (uint32_t k = 0; k <= segments; ++k) {
      float phi = 2.0f * std::numbers::pi_v<float> * float(k) / float(segments);
      glm::vec3 d(st * std::cos(phi), ct, -st * std::sin(phi));
      m.vertex(d, d, glm::vec2(float(k) / float(segments), float(r) / float(rings)));
    }
  }
  for (uint32_t r = 0; r < rings; ++r)
    for (uint32_t k = 0; k < segments; ++k) {
      uint32_t a = r * (segments + 1) + k, b = a + segments + 1;
      if (r + 1 < rings) m.tri(a, b, b + 1);  // at the bottom pole b and b + 1 coincide
      if (r > 0) m.tri(a, b + 1, a + 1);      // at the top pole a and a + 1 coincide
    }
  append(s, m, xf, material);
}

void add_box(Scene& s, const glm::mat4& xf, uint32_t material) {
  Mesh m;
  for (int axis = 0; axis < 3; ++axis)
    for (int sign = -1; sign <= 1; sign += 2) {
      glm::vec3 n(0.0f), u(0.0f), v(0.0f);
      n[axis] = float(sign);
      u[(axis + 1) % 3] = 1.0f;
      v[(axis + 2) % 3] = 1.0f;
      if (sign < 0) std::swap(u, v);  // keeps u x v = n, so the quad winds outwards
      uint32_t base = uint32_t(m.p.size());
      const float c[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
      for (auto& q : c) m.vertex(n + q[0] * u + q[1] * v, n, glm::vec2(0.5f + 0.5f * q[0], 0.5f + 0.5f * q[1]));
      m.tri(base, base + 1, base + 2);
      m.tri(base, base + 2, base + 3);
    }
  append(s, m, xf, material);
}

void add_torus(Scene& s, const glm::mat4& xf, uint32_t material, float major, float minor, uint32_t segments,
               uint32_t sides) {
  Mesh m;
  for (uint32_t i = 0; i <= segments; ++i) {
    float a = 2.0f * std::numbers::pi_v<float> * float(i) / float(segments);
    glm::vec3 radial(std::cos(a), 0.0f, -std::sin(a));
    for (uint32_t j = 0; j <= sides; ++j) {
      float b = 2.0f * std::numbers::pi_v<float> * float(j) / float(sides);
      glm::vec3 n = std::cos(b) * radial + std::sin(b) * glm::vec3(0.0f, 1.0f, 0.0f);
      m.vertex(major * radial + minor * n, n, glm::vec2(float(i) / float(segments), float(j) / float(sides)));
    }
  }
  for (uint32_t i = 0; i < segments; ++i)
    for (uint32_t j = 0; j < sides; ++j) {
      uint32_t a = i * (sides + 1) + j, b = a + sides + 1;
      m.tri(a, b, b + 1);
      m.tri(a, b + 1, a + 1);
    }
  append(s, m, xf, material);
}

void add_cylinder(Scene& s, const glm::mat4& xf, uint32_t material, uint32_t segments) {
  Mesh m;
  for (uint32_t i = 0; i <= segments; ++i) {
    float a = 2.0f * std::numbers::pi_v<float> * float(i) / float(segments);
    glm::vec3 radial(std::cos(a), 0.0f, -std::sin(a));
    float u = float(i) / float(segments);
    m.vertex(radial, radial, glm::vec2(u, 0.0f));
    m.vertex(radial + glm::vec3(0.0f, 1.0f, 0.0f), radial, glm::vec2(u, 1.0f));
  }
  for (uint32_t i = 0; i < segments; ++i) {
    uint32_t a = 2 * i;
    m.tri(a, a + 2, a + 3);
    m.tri(a, a + 3, a + 1);
  }
  for (int cap = 0; cap < 2; ++cap) {
    float y = float(cap);
    glm::vec3 n(0.0f, cap ? 1.0f : -1.0f, 0.0f);
    uint32_t centre = uint32_t(m.p.size());
    m.vertex(glm::vec3(0.0f, y, 0.0f), n, glm::vec2(0.5f));
    for (uint32_t i = 0; i <= segments; ++i) {
      float a = 2.0f * std::numbers::pi_v<float> * float(i) / float(segments);
      m.vertex(glm::vec3(std::cos(a), y, -std::sin(a)), n,
               glm::vec2(0.5f + 0.5f * std::cos(a), 0.5f + 0.5f * std::sin(a)));
    }
    for (uint32_t i = 0; i < segments; ++i) {
      if (cap)
        m.tri(centre, centre + 1 + i, centre + 2 + i);
      else
        m.tri(centre, centre + 2 + i, centre + 1 + i);
    }
  }
  append(s, m, xf, material);
}

void add_ground(Scene& s, const glm::mat4& xf, uint32_t material, float uv_repeat) {
  Mesh m;
  glm::vec3 n(0.0f, 1.0f, 0.0f);
  m.vertex({-1, 0, 1}, n, {0, 0});
  m.vertex({1, 0, 1}, n, {uv_repeat, 0});
  m.vertex({1, 0, -1}, n, {uv_repeat, uv_repeat});
  m.vertex({-1, 0, -1}, n, {0, uv_repeat});
  m.tri(0, 1, 2);
  m.tri(0, 2, 3);
  append(s, m, xf, material);
}

Texture checker_texture(uint32_t size, uint32_t cells) {
  Texture t;
  t.width = t.height = size;
  t.rgba8.resize(size_t(size) * size);
  for (uint32_t y = 0; y < size; ++y)
    for (uint32_t x = 0; x < size; ++x) {
      bool odd = ((x * cells / size) + (y * cells / size)) & 1u;
      uint32_t g = odd ? 0xb4u : 0x78u;  // sRGB 180 and 120: linear 0.46 and 0.19
      t.rgba8[size_t(y) * size + x] = g | (g << 8) | (g << 16) | 0xff000000u;
    }
  return t;
}

glm::mat4 ScenePart::matrix() const {
  return glm::translate(glm::mat4(1.0f), translation) * glm::mat4_cast(rotation) * glm::scale(glm::mat4(1.0f), scale);
}

void append_transformed(Scene& out, const Scene& in, const glm::mat4& m) {
  glm::mat3 nm = glm::transpose(glm::inverse(glm::mat3(m)));
  bool mirror = glm::determinant(glm::mat3(m)) < 0.0f;
  for (size_t t = 0; t < in.triangle_count(); ++t) {
    glm::vec3 p[3], n[3];
    glm::vec2 uv[3];
    for (int k = 0; k < 3; ++k) {
      int src = mirror ? (3 - k) % 3 : k;  // 0, 2, 1 when mirrored
      p[k] = glm::vec3(m * glm::vec4(in.positions[3 * t + src], 1.0f));
      glm::vec3 nn = nm * in.normals[3 * t + src];
      float len = glm::length(nn);
      n[k] = len > 0.0f ? nn / len : nn;
      uv[k] = in.uvs[3 * t + src];
    }
    out.add_triangle(p, n, uv, in.material[t]);
  }
}

Scene flatten(const SceneParts& parts) {
  Scene s;
  s.materials = parts.materials;
  s.textures = parts.textures;
  s.camera = parts.camera;
  for (const ScenePart& part : parts.parts) append_transformed(s, part.mesh, part.matrix());
  return s;
}

SceneParts demo_scene_parts() {
  using glm::vec3;
  SceneParts d;
  d.textures.push_back(checker_texture(64, 8));
  d.materials = {
      {glm::vec4(1.0f), 0},                        // ground: the checker texture
      {glm::vec4(0.72f, 0.12f, 0.08f, 1.0f), -1},  // red sphere
      {glm::vec4(0.8f, 0.8f, 0.78f, 1.0f), -1},    // white box
      {glm::vec4(0.85f, 0.6f, 0.2f, 1.0f), -1},    // gold torus
      {glm::vec4(0.15f, 0.3f, 0.7f, 1.0f), -1},    // blue column
  };
  const glm::mat4 I(1.0f);
  auto part = [&](const char* name, auto build, vec3 t, glm::quat r, vec3 s) {
    ScenePart p;
    p.name = name;
    build(p.mesh);
    p.translation = t;
    p.rotation = r;
    p.scale = s;
    d.parts.push_back(std::move(p));
  };
  const glm::quat none(1.0f, 0.0f, 0.0f, 0.0f);
  part(
      "ground", [&](Scene& m) { add_ground(m, I, 0, 15.0f); }, vec3(0.0f), none, vec3(30.0f, 1.0f, 30.0f));
  part(
      "sphere", [&](Scene& m) { add_uv_sphere(m, I, 1, 32, 16); }, vec3(-0.75f, 0.5f, 0.15f), none, vec3(0.5f));
  part(
      "box", [&](Scene& m) { add_box(m, I, 2); }, vec3(0.45f, 0.3f, 0.55f), glm::angleAxis(0.5f, vec3(0, 1, 0)),
      vec3(0.3f));
  part(
      "torus", [&](Scene& m) { add_torus(m, I, 3, 0.38f, 0.12f, 32, 12); }, vec3(0.35f, 0.48f, -0.55f),
      glm::angleAxis(1.1f, glm::normalize(vec3(1, 0, 0.3f))), vec3(1.0f));
  part(
      "column", [&](Scene& m) { add_cylinder(m, I, 4, 24); }, vec3(-0.25f, 0.0f, -1.05f), none,
      vec3(0.16f, 1.3f, 0.16f));
  Camera c;
  c.position = vec3(2.9f, 2.4f, 3.6f);
  c.forward = glm::normalize(vec3(-0.15f, 0.15f, -0.2f) - c.position);
  c.up = vec3(0.0f, 1.0f, 0.0f);
  c.yfov = 0.62f;
  d.camera = c;
  return d;
}

}  // namespace sbn::render
