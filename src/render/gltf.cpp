#include "render/gltf.h"

#include <tiny_gltf.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <tuple>

#include "render/image.h"
#include "render/image_check.h"
#include "util/atomic_file.h"

namespace sbn::render {

namespace {

std::string one_line(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

bool ends_with(const std::string& s, const char* suffix) {
  size_t n = std::strlen(suffix);
  if (s.size() < n) return false;
  for (size_t i = 0; i < n; ++i)
    if (std::tolower(static_cast<unsigned char>(s[s.size() - n + i])) != suffix[i]) return false;
  return true;
}

// ---- reading ----

struct Reader {
  const tinygltf::Model& model;
  const std::string& path;

  [[noreturn]] void fail(const std::string& what) const { throw std::runtime_error(path + ": " + what); }

  // Byte pointer and stride of element 0 of an accessor, range-checked.
  const unsigned char* elements(const tinygltf::Accessor& a, size_t element_bytes, size_t* stride) const {
    if (a.sparse.isSparse) fail("sparse accessors are not supported");
    if (a.bufferView < 0 || a.bufferView >= int(model.bufferViews.size())) fail("accessor without a buffer view");
    const tinygltf::BufferView& v = model.bufferViews[size_t(a.bufferView)];
    if (v.buffer < 0 || v.buffer >= int(model.buffers.size())) fail("buffer view without a buffer");
    const tinygltf::Buffer& b = model.buffers[size_t(v.buffer)];
    *stride = v.byteStride ? v.byteStride : element_bytes;
    // Checked arithmetic: a crafted count or offset (2^63, 6148914691236517206) must not
    // wrap a sum or a product around to a small number that passes the check.
    size_t view_end = 0, need = 0;
    if (__builtin_add_overflow(v.byteOffset, v.byteLength, &view_end) || view_end > b.data.size())
      fail("buffer view runs past its buffer");
    if (a.count > 0 &&
        (__builtin_mul_overflow(a.count - 1, *stride, &need) || __builtin_add_overflow(need, element_bytes, &need) ||
         __builtin_add_overflow(need, a.byteOffset, &need) || need > v.byteLength))
      fail("accessor runs past its buffer view");
    if (a.byteOffset > v.byteLength) fail("accessor runs past its buffer view");
    return b.data.data() + v.byteOffset + a.byteOffset;
  }

  // Float components of an accessor (FLOAT, or normalized UNSIGNED_BYTE / UNSIGNED_SHORT).
  std::vector<float> floats(int index, int components, const char* what) const {
    if (index < 0 || index >= int(model.accessors.size())) fail(std::string(what) + ": bad accessor index");
    const tinygltf::Accessor& a = model.accessors[size_t(index)];
    if (tinygltf::GetNumComponentsInType(uint32_t(a.type)) != components)
      fail(std::string(what) + ": expected " + std::to_string(components) + " components");
    int csize = tinygltf::GetComponentSizeInBytes(uint32_t(a.componentType));
    bool ok = a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT ||
              (a.normalized && (a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                                a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT));
    if (!ok || csize <= 0) fail(std::string(what) + ": unsupported component type");
    size_t stride;
    const unsigned char* p = elements(a, size_t(csize) * components, &stride);
    size_t values = 0;  // cannot overflow once elements() passed, but say so in code
    if (__builtin_mul_overflow(a.count, size_t(components), &values)) fail(std::string(what) + ": count too large");
    std::vector<float> out(values);
    for (size_t i = 0; i < a.count; ++i)
      for (int c = 0; c < components; ++c) {
        const unsigned char* e = p + i * stride + size_t(c) * csize;
        float v;
        if (a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT) {
          std::memcpy(&v, e, 4);
        } else if (csize == 1) {
          v = float(*e) / 255.0f;
        } else {
          uint16_t u;
          std::memcpy(&u, e, 2);
          v = float(u) / 65535.0f;
        }
        out[i * size_t(components) + size_t(c)] = v;
      }
    return out;
  }

  std::vector<uint32_t> indices(int index) const {
    if (index < 0 || index >= int(model.accessors.size())) fail("indices: bad accessor index");
    const tinygltf::Accessor& a = model.accessors[size_t(index)];
    if (a.type != TINYGLTF_TYPE_SCALAR) fail("indices: not scalar");
    int csize = tinygltf::GetComponentSizeInBytes(uint32_t(a.componentType));
    if (a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
        a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
      fail("indices: unsupported component type");
    size_t stride;
    const unsigned char* p = elements(a, size_t(csize), &stride);
    std::vector<uint32_t> out(a.count);
    for (size_t i = 0; i < a.count; ++i) {
      const unsigned char* e = p + i * stride;
      if (csize == 1) {
        out[i] = *e;
      } else if (csize == 2) {
        uint16_t u;
        std::memcpy(&u, e, 2);
        out[i] = u;
      } else {
        std::memcpy(&out[i], e, 4);
      }
    }
    return out;
  }
};

glm::mat4 node_matrix(const tinygltf::Node& n) {
  if (n.matrix.size() == 16) {
    glm::mat4 m;
    for (int i = 0; i < 16; ++i) glm::value_ptr(m)[i] = float(n.matrix[size_t(i)]);  // column-major, like glTF
    return m;
  }
  glm::mat4 m(1.0f);
  if (n.translation.size() == 3)
    m = glm::translate(m, glm::vec3(float(n.translation[0]), float(n.translation[1]), float(n.translation[2])));
  if (n.rotation.size() == 4)
    m *= glm::mat4_cast(
        glm::quat(float(n.rotation[3]), float(n.rotation[0]), float(n.rotation[1]), float(n.rotation[2])));
  if (n.scale.size() == 3) m = glm::scale(m, glm::vec3(float(n.scale[0]), float(n.scale[1]), float(n.scale[2])));
  return m;
}

Texture convert_image(const Reader& r, const tinygltf::Image& img, const tinygltf::Sampler* sampler) {
  if (img.width <= 0 || img.height <= 0 || img.image.empty()) r.fail("image '" + img.uri + "' has no pixels");
  if (img.component < 1 || img.component > 4 || (img.bits != 8 && img.bits != 16))
    r.fail("image '" + img.uri + "': unsupported pixel format");
  Texture t;
  t.width = uint32_t(img.width);
  t.height = uint32_t(img.height);
  size_t count = size_t(t.width) * t.height, bytes = size_t(img.bits / 8);
  if (img.image.size() < count * size_t(img.component) * bytes) r.fail("image '" + img.uri + "' is truncated");
  t.rgba8.resize(count);
  for (size_t i = 0; i < count; ++i) {
    uint32_t c[4] = {0, 0, 0, 255};
    for (int k = 0; k < img.component; ++k) {
      const unsigned char* e = img.image.data() + (i * size_t(img.component) + size_t(k)) * bytes;
      c[k] = bytes == 1 ? *e : uint32_t((e[0] | (e[1] << 8)) + 128) / 257u;  // 16-bit: nearest 8-bit
    }
    if (img.component <= 2) c[1] = c[2] = c[0];  // grey (+ alpha)
    if (img.component == 2) c[3] = img.image[(i * 2 + 1) * bytes];
    t.rgba8[i] = c[0] | (c[1] << 8) | (c[2] << 16) | (c[3] << 24);
  }
  if (sampler) {
    t.clamp_s = sampler->wrapS == TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE;
    t.clamp_t = sampler->wrapT == TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE;
  }
  return t;
}

struct Loader {
  Reader r;
  Scene scene;
  std::map<int, int> texture_of_gltf;   // glTF texture index -> Scene texture
  std::map<int, uint32_t> material_of;  // glTF material (-1: none) -> Scene material

  int texture(int gltf_texture) {
    auto it = texture_of_gltf.find(gltf_texture);
    if (it != texture_of_gltf.end()) return it->second;
    const auto& m = r.model;
    if (gltf_texture < 0 || gltf_texture >= int(m.textures.size())) r.fail("bad texture index");
    const tinygltf::Texture& tex = m.textures[size_t(gltf_texture)];
    if (tex.source < 0 || tex.source >= int(m.images.size())) r.fail("texture without an image");
    const tinygltf::Sampler* s =
        tex.sampler >= 0 && tex.sampler < int(m.samplers.size()) ? &m.samplers[size_t(tex.sampler)] : nullptr;
    scene.textures.push_back(convert_image(r, m.images[size_t(tex.source)], s));
    int id = int(scene.textures.size() - 1);
    texture_of_gltf[gltf_texture] = id;
    return id;
  }

  uint32_t material(int gltf_material) {
    auto it = material_of.find(gltf_material);
    if (it != material_of.end()) return it->second;
    Material mat;
    if (gltf_material >= 0) {
      if (gltf_material >= int(r.model.materials.size())) r.fail("bad material index");
      const auto& pbr = r.model.materials[size_t(gltf_material)].pbrMetallicRoughness;
      if (pbr.baseColorFactor.size() == 4)
        mat.base_color = glm::vec4(float(pbr.baseColorFactor[0]), float(pbr.baseColorFactor[1]),
                                   float(pbr.baseColorFactor[2]), float(pbr.baseColorFactor[3]));
      if (pbr.baseColorTexture.index >= 0) mat.texture = texture(pbr.baseColorTexture.index);
    }
    uint32_t id = scene.add_material(mat);
    material_of[gltf_material] = id;
    return id;
  }

  int uv_set(int gltf_material) const {
    if (gltf_material < 0 || gltf_material >= int(r.model.materials.size())) return 0;
    const auto& t = r.model.materials[size_t(gltf_material)].pbrMetallicRoughness.baseColorTexture;
    return t.index >= 0 ? t.texCoord : 0;
  }

  void primitive(const tinygltf::Primitive& prim, const glm::mat4& xf) {
    int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
    if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN)
      return;  // points and lines have no area to light
    auto pos_it = prim.attributes.find("POSITION");
    if (pos_it == prim.attributes.end()) r.fail("primitive without POSITION");
    std::vector<float> pos = r.floats(pos_it->second, 3, "POSITION");
    size_t vcount = pos.size() / 3;
    std::vector<float> nor, uv;
    if (auto it = prim.attributes.find("NORMAL"); it != prim.attributes.end()) {
      nor = r.floats(it->second, 3, "NORMAL");
      if (nor.size() != pos.size()) r.fail("NORMAL count differs from POSITION");
    }
    uint32_t mat = material(prim.material);
    if (scene.materials[mat].texture >= 0) {
      std::string name = "TEXCOORD_" + std::to_string(uv_set(prim.material));
      auto it = prim.attributes.find(name);
      if (it == prim.attributes.end()) r.fail("textured primitive without " + name);
      uv = r.floats(it->second, 2, name.c_str());
      if (uv.size() / 2 != vcount) r.fail(name + " count differs from POSITION");
    }
    std::vector<uint32_t> idx;
    if (prim.indices >= 0) {
      idx = r.indices(prim.indices);
    } else {
      idx.resize(vcount);
      for (size_t i = 0; i < vcount; ++i) idx[i] = uint32_t(i);
    }
    for (uint32_t i : idx)
      if (i >= vcount) r.fail("index " + std::to_string(i) + " out of range");
    std::vector<uint32_t> tris;
    if (mode == TINYGLTF_MODE_TRIANGLES) {
      tris.assign(idx.begin(), idx.begin() + long(idx.size() / 3 * 3));
    } else {
      for (size_t i = 2; i < idx.size(); ++i) {
        if (mode == TINYGLTF_MODE_TRIANGLE_FAN)
          tris.insert(tris.end(), {idx[0], idx[i - 1], idx[i]});
        else if (i % 2 == 0)
          tris.insert(tris.end(), {idx[i - 2], idx[i - 1], idx[i]});
        else
          tris.insert(tris.end(), {idx[i - 1], idx[i - 2], idx[i]});
      }
    }
    Scene local;
    for (size_t t = 0; t + 2 < tris.size(); t += 3) {
      glm::vec3 p[3], n[3];
      glm::vec2 tc[3];
      for (int k = 0; k < 3; ++k) {
        size_t v = tris[t + size_t(k)];
        p[k] = glm::vec3(pos[3 * v], pos[3 * v + 1], pos[3 * v + 2]);
        tc[k] = uv.empty() ? glm::vec2(0.0f) : glm::vec2(uv[2 * v], uv[2 * v + 1]);
      }
      glm::vec3 face = glm::cross(p[1] - p[0], p[2] - p[0]);
      float len = glm::length(face);
      if (!(len > 0.0f) || !std::isfinite(len)) continue;  // degenerate: no normal, no area
      for (int k = 0; k < 3; ++k) {
        size_t v = tris[t + size_t(k)];
        glm::vec3 nn = nor.empty() ? face / len : glm::vec3(nor[3 * v], nor[3 * v + 1], nor[3 * v + 2]);
        n[k] = glm::length(nn) > 0.0f ? glm::normalize(nn) : face / len;
      }
      local.add_triangle(p, n, tc, mat);
    }
    append_transformed(scene, local, xf);
  }

  void node(int index, const glm::mat4& parent, int depth) {
    if (index < 0 || index >= int(r.model.nodes.size())) r.fail("bad node index");
    if (depth > 256) r.fail("node hierarchy too deep (a cycle?)");
    const tinygltf::Node& n = r.model.nodes[size_t(index)];
    glm::mat4 xf = parent * node_matrix(n);
    if (n.mesh >= 0) {
      if (n.mesh >= int(r.model.meshes.size())) r.fail("bad mesh index");
      for (const auto& prim : r.model.meshes[size_t(n.mesh)].primitives) primitive(prim, xf);
    }
    if (n.camera >= 0 && !scene.camera && n.camera < int(r.model.cameras.size()) &&
        r.model.cameras[size_t(n.camera)].type == "perspective") {
      Camera c;
      c.position = glm::vec3(xf * glm::vec4(0, 0, 0, 1));
      c.forward = glm::normalize(glm::vec3(xf * glm::vec4(0, 0, -1, 0)));
      c.up = glm::normalize(glm::vec3(xf * glm::vec4(0, 1, 0, 0)));
      c.yfov = float(r.model.cameras[size_t(n.camera)].perspective.yfov);
      if (!(c.yfov > 0.0f && c.yfov < 3.1f)) r.fail("camera yfov out of range");
      scene.camera = c;
    }
    for (int child : n.children) node(child, xf, depth + 1);
  }
};

}  // namespace

namespace {

// tinygltf's own decoder, behind two checks: the image's buffer view lies inside its buffer
// (tinygltf 2.7.0 passes &buffer.data[byteOffset] and byteLength unchecked, so a crafted
// view made stb read past the buffer), and render/image_check.h. user_data is the model
// being loaded; its buffers and views are parsed before the images.
bool load_checked_image(tinygltf::Image* image, const int index, std::string* err, std::string* warn, int width,
                        int height, const unsigned char* bytes, int size, void* user_data) {
  const auto& model = *static_cast<const tinygltf::Model*>(user_data);
  std::string problem;
  if (image->bufferView >= 0) {
    const tinygltf::BufferView& v = model.bufferViews.at(size_t(image->bufferView));  // tinygltf checked the index
    size_t end = 0;
    if (v.buffer < 0 || size_t(v.buffer) >= model.buffers.size() ||
        __builtin_add_overflow(v.byteOffset, v.byteLength, &end) || end > model.buffers[size_t(v.buffer)].data.size())
      problem = "buffer view runs past its buffer";
  }
  if (problem.empty()) problem = image_problem(bytes, size > 0 ? size_t(size) : 0);
  if (!problem.empty()) {
    if (err) *err += "image " + std::to_string(index) + ": " + problem + "\n";
    return false;
  }
  return tinygltf::LoadImageData(image, index, err, warn, width, height, bytes, size, nullptr);  // default options
}

}  // namespace

Scene load_gltf(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw std::runtime_error(path + ": cannot open file");
  tinygltf::TinyGLTF gltf;
  tinygltf::Model model;
  gltf.SetImageLoader(load_checked_image, &model);
  std::string err, warn;
  bool ok = false;
  try {
    ok = ends_with(path, ".glb") ? gltf.LoadBinaryFromFile(&model, &err, &warn, path)
                                 : gltf.LoadASCIIFromFile(&model, &err, &warn, path);
  } catch (const std::exception& e) {
    // tinygltf 2.9.5 (Debian 13) lets std::out_of_range escape on some malformed files.
    throw std::runtime_error(path + ": not a readable glTF file (" + one_line(e.what()) + ")");
  }
  if (!ok) throw std::runtime_error(path + ": not a readable glTF file (" + one_line(err.empty() ? warn : err) + ")");
  Loader l{Reader{model, path}, {}, {}, {}};
  if (!model.scenes.empty()) {
    int s = model.defaultScene >= 0 && model.defaultScene < int(model.scenes.size()) ? model.defaultScene : 0;
    for (int n : model.scenes[size_t(s)].nodes) l.node(n, glm::mat4(1.0f), 0);
  } else {
    std::vector<bool> child(model.nodes.size(), false);
    for (const auto& n : model.nodes)
      for (int c : n.children)
        if (c >= 0 && c < int(child.size())) child[size_t(c)] = true;
    for (size_t i = 0; i < model.nodes.size(); ++i)
      if (!child[i]) l.node(int(i), glm::mat4(1.0f), 0);
  }
  if (l.scene.triangle_count() == 0) throw std::runtime_error(path + ": the scene has no triangles");
  return std::move(l.scene);
}

// ---- writing ----

namespace {

struct BinWriter {
  std::string bytes;
  nlohmann::json views = nlohmann::json::array(), accessors = nlohmann::json::array();
  int view(const void* data, size_t size, int target) {
    while (bytes.size() % 4) bytes.push_back('\0');
    nlohmann::json v = {{"buffer", 0}, {"byteOffset", bytes.size()}, {"byteLength", size}};
    if (target) v["target"] = target;
    bytes.append(static_cast<const char*>(data), size);
    views.push_back(v);
    return int(views.size() - 1);
  }
  int accessor(int view, int component, size_t count, const char* type, nlohmann::json extra = {}) {
    nlohmann::json a = {{"bufferView", view}, {"componentType", component}, {"count", count}, {"type", type}};
    for (auto& [k, v] : extra.items()) a[k] = v;
    accessors.push_back(a);
    return int(accessors.size() - 1);
  }
};

std::string png_bytes(const Texture& t) {
  std::vector<uint8_t> px(size_t(t.width) * t.height * 4);
  for (size_t i = 0; i < t.rgba8.size(); ++i)
    for (int k = 0; k < 4; ++k) px[4 * i + size_t(k)] = uint8_t(t.rgba8[i] >> (8 * k));
  return encode_png_rgba8(t.width, t.height, px);
}

}  // namespace

void write_gltf(const Scene& scene, const std::string& path) {
  SceneParts parts;
  parts.materials = scene.materials;
  parts.textures = scene.textures;
  parts.camera = scene.camera;
  ScenePart p;
  p.name = "mesh";
  p.mesh = scene;
  p.mesh.materials.clear();
  p.mesh.textures.clear();
  parts.parts.push_back(std::move(p));
  write_gltf(parts, path);
}

void write_gltf(const SceneParts& scene, const std::string& path) {
  const bool glb = ends_with(path, ".glb");
  std::filesystem::path fs_path(path);
  const std::string stem = fs_path.stem().string();
  BinWriter bin;
  nlohmann::json j;
  j["asset"] = {{"version", "2.0"}, {"generator", "sbn-make-scene"}};
  nlohmann::json meshes = nlohmann::json::array(), nodes = nlohmann::json::array(), roots = nlohmann::json::array();
  for (const ScenePart& part : scene.parts) {
    nlohmann::json prims = nlohmann::json::array();
    for (uint32_t mat = 0; mat < scene.materials.size(); ++mat) {
      // Shared vertices: identical corners (position, normal, uv) become one vertex.
      std::map<std::tuple<float, float, float, float, float, float, float, float>, uint32_t> seen;
      std::vector<float> pos, nor, uv;
      std::vector<uint32_t> idx;
      for (size_t t = 0; t < part.mesh.triangle_count(); ++t) {
        if (part.mesh.material[t] != mat) continue;
        for (int k = 0; k < 3; ++k) {
          const glm::vec3 &P = part.mesh.positions[3 * t + size_t(k)], &N = part.mesh.normals[3 * t + size_t(k)];
          const glm::vec2& T = part.mesh.uvs[3 * t + size_t(k)];
          auto key = std::make_tuple(P.x, P.y, P.z, N.x, N.y, N.z, T.x, T.y);
          auto [it, fresh] = seen.emplace(key, uint32_t(pos.size() / 3));
          if (fresh) {
            pos.insert(pos.end(), {P.x, P.y, P.z});
            nor.insert(nor.end(), {N.x, N.y, N.z});
            uv.insert(uv.end(), {T.x, T.y});
          }
          idx.push_back(it->second);
        }
      }
      if (idx.empty()) continue;
      size_t vcount = pos.size() / 3;
      glm::vec3 lo(pos[0], pos[1], pos[2]), hi = lo;
      for (size_t v = 0; v < vcount; ++v) {
        glm::vec3 q(pos[3 * v], pos[3 * v + 1], pos[3 * v + 2]);
        lo = glm::min(lo, q);
        hi = glm::max(hi, q);
      }
      nlohmann::json attrs;
      attrs["POSITION"] = bin.accessor(bin.view(pos.data(), pos.size() * 4, 34962), 5126, vcount, "VEC3",
                                       {{"min", {lo.x, lo.y, lo.z}}, {"max", {hi.x, hi.y, hi.z}}});
      attrs["NORMAL"] = bin.accessor(bin.view(nor.data(), nor.size() * 4, 34962), 5126, vcount, "VEC3");
      attrs["TEXCOORD_0"] = bin.accessor(bin.view(uv.data(), uv.size() * 4, 34962), 5126, vcount, "VEC2");
      int indices;
      if (vcount <= 65535) {
        std::vector<uint16_t> i16(idx.begin(), idx.end());
        indices = bin.accessor(bin.view(i16.data(), i16.size() * 2, 34963), 5123, i16.size(), "SCALAR");
      } else {
        indices = bin.accessor(bin.view(idx.data(), idx.size() * 4, 34963), 5125, idx.size(), "SCALAR");
      }
      prims.push_back({{"attributes", attrs}, {"indices", indices}, {"material", mat}, {"mode", 4}});
    }
    if (prims.empty()) continue;
    meshes.push_back({{"name", part.name}, {"primitives", prims}});
    nlohmann::json node = {{"name", part.name}, {"mesh", meshes.size() - 1}};
    if (part.translation != glm::vec3(0.0f))
      node["translation"] = {part.translation.x, part.translation.y, part.translation.z};
    if (part.rotation != glm::quat(1.0f, 0.0f, 0.0f, 0.0f))
      node["rotation"] = {part.rotation.x, part.rotation.y, part.rotation.z, part.rotation.w};
    if (part.scale != glm::vec3(1.0f)) node["scale"] = {part.scale.x, part.scale.y, part.scale.z};
    roots.push_back(nodes.size());
    nodes.push_back(node);
  }
  if (scene.camera) {
    const Camera& c = *scene.camera;
    glm::vec3 f = glm::normalize(c.forward), right = glm::normalize(glm::cross(f, c.up)), up = glm::cross(right, f);
    glm::quat q = glm::quat_cast(glm::mat3(right, up, -f));
    j["cameras"] = {{{"type", "perspective"}, {"perspective", {{"yfov", c.yfov}, {"znear", 0.01}}}}};
    roots.push_back(nodes.size());
    nodes.push_back({{"name", "camera"},
                     {"camera", 0},
                     {"translation", {c.position.x, c.position.y, c.position.z}},
                     {"rotation", {q.x, q.y, q.z, q.w}}});
  }
  nlohmann::json materials = nlohmann::json::array();
  for (const Material& m : scene.materials) {
    nlohmann::json pbr = {{"baseColorFactor", {m.base_color.r, m.base_color.g, m.base_color.b, m.base_color.a}},
                          {"metallicFactor", 0.0},
                          {"roughnessFactor", 1.0}};
    if (m.texture >= 0) pbr["baseColorTexture"] = {{"index", m.texture}};
    materials.push_back({{"pbrMetallicRoughness", pbr}});
  }
  std::vector<std::pair<std::string, std::string>> side_files;  // name, bytes (for .gltf)
  if (!scene.textures.empty()) {
    nlohmann::json images = nlohmann::json::array(), textures = nlohmann::json::array(),
                   samplers = nlohmann::json::array();
    for (size_t i = 0; i < scene.textures.size(); ++i) {
      const Texture& t = scene.textures[i];
      std::string png = png_bytes(t);
      if (glb) {
        images.push_back({{"bufferView", bin.view(png.data(), png.size(), 0)}, {"mimeType", "image/png"}});
      } else {
        std::string name = stem + "_texture" + std::to_string(i) + ".png";
        images.push_back({{"uri", name}});
        side_files.emplace_back(name, png);
      }
      samplers.push_back({{"magFilter", 9729},
                          {"minFilter", 9729},
                          {"wrapS", t.clamp_s ? 33071 : 10497},
                          {"wrapT", t.clamp_t ? 33071 : 10497}});
      textures.push_back({{"source", i}, {"sampler", i}});
    }
    j["images"] = images;
    j["samplers"] = samplers;
    j["textures"] = textures;
  }
  while (bin.bytes.size() % 4) bin.bytes.push_back('\0');
  nlohmann::json buffer = {{"byteLength", bin.bytes.size()}};
  if (!glb) {
    buffer["uri"] = stem + ".bin";
    side_files.emplace_back(stem + ".bin", bin.bytes);
  }
  j["buffers"] = {buffer};
  j["bufferViews"] = bin.views;
  j["accessors"] = bin.accessors;
  j["materials"] = materials;
  j["meshes"] = meshes;
  j["nodes"] = nodes;
  j["scene"] = 0;
  j["scenes"] = {{{"nodes", roots}}};
  if (glb) {
    std::string json = j.dump();
    while (json.size() % 4) json.push_back(' ');
    auto u32 = [](std::string& s, uint32_t v) {
      for (int k = 0; k < 4; ++k) s.push_back(char((v >> (8 * k)) & 0xff));
    };
    std::string out;
    u32(out, 0x46546C67u);  // "glTF"
    u32(out, 2);
    u32(out, uint32_t(12 + 8 + json.size() + 8 + bin.bytes.size()));
    u32(out, uint32_t(json.size()));
    u32(out, 0x4E4F534Au);  // "JSON"
    out += json;
    u32(out, uint32_t(bin.bytes.size()));
    u32(out, 0x004E4942u);  // "BIN\0"
    out += bin.bytes;
    write_file_atomically(path, out);
  } else {
    std::filesystem::path dir = fs_path.parent_path();
    for (const auto& [name, bytes] : side_files) write_file_atomically((dir / name).string(), bytes);
    write_file_atomically(path, j.dump(1) + "\n");
  }
}

}  // namespace sbn::render
