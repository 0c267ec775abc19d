#include "render/gltf.h"

#include <tiny_gltf.h>

#include <fcntl.h>
#include <cmath>
#include <cstring>
#include <filesystem>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string_view>
#include <tuple>

#include "render/gltf_files.h"
#include "render/image_decode.h"
#include "util/json_guard.h"

namespace sbn::render {

namespace {

std::string one_line(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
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

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

struct Loader {
  Reader r;
  const GltfLoadOptions& limits;
  Scene scene;
  uint64_t instances = 0;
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
      for (int c = 0; c < 4; ++c)
        if (!std::isfinite(mat.base_color[c]) || mat.base_color[c] < 0.0f)
          r.fail("material " + std::to_string(gltf_material) + ": baseColorFactor is negative or not finite");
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
      for (float f : uv)
        if (!std::isfinite(f)) r.fail(name + " holds a value that is not finite");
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
    if (scene.triangle_count() + tris.size() / 3 > limits.max_triangles)
      r.fail("the scene instances more than " + std::to_string(limits.max_triangles) +
             " triangles (the limit; --max-triangles raises it)");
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
    if (++instances > limits.max_instances)  // a DAG (each node listing the next twice) doubles them per level
      r.fail("the node tree has more than " + std::to_string(limits.max_instances) +
             " node instances (the limit; --max-instances raises it)");
    const tinygltf::Node& n = r.model.nodes[size_t(index)];
    glm::mat4 xf = parent * node_matrix(n);
    for (int c = 0; c < 4; ++c)
      if (!finite(glm::vec3(xf[c])) || !std::isfinite(xf[c][3]))
        r.fail("node " + std::to_string(index) + " has a transform that is not finite");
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
      if (!finite(c.position) || !finite(c.forward) || !finite(c.up)) r.fail("the camera's placement is not finite");
      c.yfov = float(r.model.cameras[size_t(n.camera)].perspective.yfov);
      if (!(c.yfov > 0.0f && c.yfov < 3.1f)) r.fail("camera yfov out of range");
      scene.camera = c;
    }
    for (int child : n.children) node(child, xf, depth + 1);
  }
};

}  // namespace

namespace {

// What tinygltf's callbacks share: the folder URIs resolve in, the first refusal (tinygltf
// would report it as "File not found", or only warn for an image), and the limits.
struct LoadContext {
  const AssetFolder* folder;
  std::string base_prefix;  // what tinygltf puts before each URI: the model's folder and '/'
  const GltfLoadOptions* options;
  const tinygltf::Model* model;
  std::string problem;
  void refuse(const std::string& why) {
    if (problem.empty()) problem = why;
  }
};

// tinygltf joins its base directory (the model's canonical folder) and the %-decoded URI,
// then tries "./URI" as well: that second try (the working directory) finds nothing.
bool uri_of(const LoadContext& c, const std::string& joined, std::string* uri) {
  if (joined.compare(0, c.base_prefix.size(), c.base_prefix) != 0) return false;
  *uri = joined.substr(c.base_prefix.size());
  return true;
}

bool file_exists(const std::string& joined, void* user) {
  auto& c = *static_cast<LoadContext*>(user);
  std::string uri;
  if (!uri_of(c, joined, &uri)) return false;
  try {
    return c.folder->exists(uri);
  } catch (const std::exception& e) {
    c.refuse(e.what());
    return false;
  }
}

std::string expand_file_path(const std::string& path, void*) { return path; }  // no ~ or $VAR

bool read_whole_file(std::vector<unsigned char>* out, std::string* err, const std::string& joined, void* user) {
  auto& c = *static_cast<LoadContext*>(user);
  std::string uri;
  try {
    if (!uri_of(c, joined, &uri)) throw std::runtime_error("'" + joined + "' is outside the model's folder");
    *out = c.folder->read(uri);
    return true;
  } catch (const std::exception& e) {
    c.refuse(e.what());
    if (err) *err += e.what();
    return false;
  }
}

bool write_whole_file(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err += "the loader writes no files";
  return false;
}

bool file_size(size_t* size, std::string* err, const std::string& joined, void* user) {
  std::vector<unsigned char> bytes;
  if (!read_whole_file(&bytes, err, joined, user)) return false;
  *size = bytes.size();
  return true;
}

// tinygltf 2.8 and later also ask for a file's size first (Debian 13 has 2.9.5).
template <class Callbacks>
void set_size_callback(Callbacks& fs) {
  if constexpr (requires { fs.GetFileSizeInBytes = &file_size; }) fs.GetFileSizeInBytes = &file_size;
}

// The image decoder for tinygltf: libpng / libjpeg-turbo (render/image_decode.h) behind a
// range check of the image's buffer view (tinygltf 2.7.0 passes &buffer.data[byteOffset]
// and byteLength unchecked). Its buffers and views are parsed before the images.
bool load_image(tinygltf::Image* image, const int index, std::string* err, std::string*, int, int,
                const unsigned char* bytes, int size, void* user) {
  auto& c = *static_cast<LoadContext*>(user);
  const tinygltf::Model& model = *c.model;
  try {
    if (image->bufferView >= 0) {
      const tinygltf::BufferView& v = model.bufferViews.at(size_t(image->bufferView));  // tinygltf checked the index
      size_t end = 0;
      if (v.buffer < 0 || size_t(v.buffer) >= model.buffers.size() ||
          __builtin_add_overflow(v.byteOffset, v.byteLength, &end) || end > model.buffers[size_t(v.buffer)].data.size())
        throw std::runtime_error("buffer view runs past its buffer");
    }
    DecodedImage d = decode_image(bytes, size > 0 ? size_t(size) : 0, c.options->max_pixels);
    image->width = int(d.width);
    image->height = int(d.height);
    image->component = d.components;
    image->bits = d.bits;
    image->pixel_type = d.bits == 16 ? TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT : TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
    image->image = std::move(d.pixels);
    return true;
  } catch (const std::exception& e) {
    const std::string why = "image " + std::to_string(index) + ": " + e.what();
    c.refuse(why);
    if (err) *err += why + "\n";
    return false;
  }
}

// Checks of the JSON before tinygltf parses it: the nesting depth (its value conversion
// recurses once per level), sizes and offsets that must be whole and not negative
// (tinygltf reads -8 as a huge unsigned value or as 0), declared buffer sizes and the
// length of data: URIs against the file limit.
std::string json_problem(std::string_view text, const GltfLoadOptions& o) {
  if (std::string deep = json_depth_problem(text); !deep.empty()) return deep;
  const nlohmann::json j = nlohmann::json::parse(text.begin(), text.end(), nullptr, false);
  if (j.is_discarded() || !j.is_object()) return "";  // tinygltf names the syntax error
  std::string problem;
  auto each = [&](const char* array, auto check) {
    auto it = j.find(array);
    if (it == j.end() || !it->is_array()) return;
    for (size_t i = 0; i < it->size() && problem.empty(); ++i)
      if ((*it)[i].is_object()) check((*it)[i], std::string(array) + "[" + std::to_string(i) + "]");
  };
  auto whole = [&](const nlohmann::json& e, const std::string& where, std::initializer_list<const char*> keys) {
    for (const char* k : keys) {
      auto f = e.find(k);
      if (f == e.end() || !problem.empty()) continue;
      if (!f->is_number_unsigned() && !(f->is_number_integer() && f->get<int64_t>() >= 0))
        problem = where + "." + k + " must be a whole number, not negative: " + f->dump();
    }
  };
  auto data_uri = [&](const nlohmann::json& e, const std::string& where) {
    auto u = e.find("uri");
    if (u == e.end() || !u->is_string() || !problem.empty()) return;
    const std::string& s = u->get_ref<const std::string&>();
    if (s.rfind("data:", 0) == 0 && s.size() / 4 * 3 > o.max_file_bytes)
      problem = where + ": its data: URI holds about " + std::to_string(s.size() / 4 * 3) +
                " bytes, more than the limit of " + std::to_string(o.max_file_bytes) + " (--max-file-bytes)";
  };
  each("buffers", [&](const nlohmann::json& e, const std::string& where) {
    whole(e, where, {"byteLength"});
    auto n = e.find("byteLength");
    if (problem.empty() && n != e.end() && n->get<uint64_t>() > o.max_file_bytes)
      problem = where + " declares " + n->dump() + " bytes, more than the limit of " +
                std::to_string(o.max_file_bytes) + " (--max-file-bytes)";
    data_uri(e, where);
  });
  each("bufferViews", [&](const nlohmann::json& e, const std::string& w) {
    whole(e, w, {"byteOffset", "byteLength", "byteStride"});
  });
  each("accessors", [&](const nlohmann::json& e, const std::string& w) { whole(e, w, {"byteOffset", "count"}); });
  each("images", data_uri);
  return problem;
}

uint32_t le32(const unsigned char* p) {
  return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}

}  // namespace

Scene load_gltf(const std::string& path, const GltfLoadOptions& options) {
  auto fail = [&](const std::string& what) { return std::runtime_error(path + ": " + one_line(what)); };
  int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);  // O_NONBLOCK: a FIFO must not hang us
  if (fd < 0) throw fail("cannot open file");
  std::vector<unsigned char> bytes;
  try {
    bytes = read_open_file(fd, std::min<uint64_t>(options.max_file_bytes, UINT32_MAX), "the file");
  } catch (const std::exception& e) {
    throw fail(e.what());
  }
  // GLB by its magic number (tinygltf checks the rest); the JSON chunk is checked like a .gltf.
  const bool glb = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
  std::string_view json(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  if (glb) {
    if (bytes.size() < 20 || le32(&bytes[16]) != 0x4E4F534Au || le32(&bytes[12]) > bytes.size() - 20)
      throw fail("not a readable glTF file (a GLB without a whole JSON chunk)");
    json = json.substr(20, le32(&bytes[12]));
  }
  if (std::string problem = json_problem(json, options); !problem.empty()) throw fail(problem);

  const std::string model_dir = std::filesystem::path(path).parent_path().string();
  std::unique_ptr<AssetFolder> folder;
  try {
    folder = std::make_unique<AssetFolder>(options.asset_root, model_dir, options.max_file_bytes);
  } catch (const std::exception& e) {
    throw fail(e.what());
  }
  tinygltf::Model model;
  LoadContext ctx{
      folder.get(), folder->model_folder() == "/" ? "/" : folder->model_folder() + "/", &options, &model, {}};
  tinygltf::FsCallbacks fs{};
  fs.FileExists = file_exists;
  fs.ExpandFilePath = expand_file_path;
  fs.ReadWholeFile = read_whole_file;
  fs.WriteWholeFile = write_whole_file;
  fs.user_data = &ctx;
  set_size_callback(fs);
  tinygltf::TinyGLTF gltf;
  gltf.SetFsCallbacks(fs);
  gltf.SetImageLoader(load_image, &ctx);
  std::string err, warn;
  bool ok = false;
  try {
    ok =
        glb ? gltf.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(), unsigned(bytes.size()),
                                        folder->model_folder())
            : gltf.LoadASCIIFromString(&model, &err, &warn, json.data(), unsigned(json.size()), folder->model_folder());
  } catch (const std::exception& e) {
    // tinygltf 2.9.5 (Debian 13) lets std::out_of_range escape on some malformed files.
    throw fail("not a readable glTF file (" + std::string(e.what()) + ")");
  }
  if (!ctx.problem.empty()) throw fail(ctx.problem);  // a refused URI or image, even one tinygltf only warned about
  if (!ok) throw fail("not a readable glTF file (" + (err.empty() ? warn : err) + ")");
  Loader l{Reader{model, path}, options, {}, 0, {}, {}};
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
  if (l.scene.triangle_count() == 0) throw fail("the scene has no triangles");
  return std::move(l.scene);
}

}  // namespace sbn::render
