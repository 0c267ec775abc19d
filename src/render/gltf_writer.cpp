#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <tuple>

#include "render/gltf.h"
#include "render/image.h"
#include "util/atomic_file.h"
#include "util/fault_point.h"

namespace sbn::render {

namespace {

std::string read_whole(const std::string& path) {
  std::string bytes;
  int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return bytes;
  char buf[1 << 16];
  for (ssize_t got; (got = ::read(fd, buf, sizeof buf)) > 0;) bytes.append(buf, size_t(got));
  ::close(fd);
  return bytes;
}

bool ends_with(const std::string& s, const char* suffix) {
  size_t n = std::strlen(suffix);
  if (s.size() < n) return false;
  for (size_t i = 0; i < n; ++i)
    if (std::tolower(static_cast<unsigned char>(s[s.size() - n + i])) != suffix[i]) return false;
  return true;
}

}  // namespace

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

bool alive(long pid) { return pid == long(getpid()) || ::kill(pid_t(pid), 0) == 0 || errno == EPERM; }

// Removes NAME.staged.PID files beside the scene of runs that are no longer alive (the
// scene the directory now holds names none of them).
void remove_dead_runs_staged_files(const std::filesystem::path& dir, const std::vector<std::string>& names) {
  DIR* d = ::opendir(dir.empty() ? "." : dir.c_str());
  if (!d) return;
  std::vector<std::string> dead;
  while (dirent* e = ::readdir(d)) {
    const std::string entry = e->d_name;
    for (const std::string& name : names) {
      const std::string head = name + ".staged.";
      if (entry.size() <= head.size() || entry.compare(0, head.size(), head) != 0) continue;
      const std::string digits = entry.substr(head.size());
      if (digits.size() < 10 && digits.find_first_not_of("0123456789") == std::string::npos &&
          !alive(std::stol(digits)))
        dead.push_back(entry);
    }
  }
  ::closedir(d);
  for (const std::string& entry : dead) ::unlink((dir / entry).c_str());
}

// A .gltf names its side files, so replacing them one by one would leave, if killed in
// between, a new s.bin under the old s.gltf: a scene that no longer loads. Instead the new
// side files go under staged names, a .gltf naming those replaces the old one, then the
// side files get their final names and the final .gltf replaces the interim one. At every
// moment the .gltf in place names files that exist and match it. Fault points
// (util/fault_point.h): "scene-interim", "scene-side-files", "scene-final".
void write_gltf_with_side_files(const std::string& path, nlohmann::json j,
                                const std::vector<std::pair<std::string, std::string>>& side_files) {
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  const std::string tag = ".staged." + std::to_string(getpid());
  auto inject = [&](const char* step) {
    if (int e = fault_at(step, path.c_str()))
      throw std::runtime_error("cannot write '" + path + "': " + std::strerror(e));
  };
  auto rename_uris = [&](nlohmann::json& doc, const std::string& suffix) {
    for (auto& b : doc["buffers"]) b["uri"] = b["uri"].get<std::string>() + suffix;
    if (doc.contains("images"))
      for (auto& i : doc["images"]) i["uri"] = i["uri"].get<std::string>() + suffix;
  };
  std::vector<std::string> names;
  for (const auto& [name, bytes] : side_files) names.push_back(name);
  try {
    for (const auto& [name, bytes] : side_files) write_file_atomically((dir / (name + tag)).string(), bytes);
    nlohmann::json interim = j;
    rename_uris(interim, tag);
    inject("scene-interim");
    write_file_atomically(path, interim.dump(1) + "\n");
    inject("scene-side-files");
    for (const auto& [name, bytes] : side_files) write_file_atomically((dir / name).string(), bytes);
    inject("scene-final");
    write_file_atomically(path, j.dump(1) + "\n");
  } catch (...) {
    // The staged files may be named by the interim .gltf if it is in place: keep them then.
    if (read_whole(path).find(tag) == std::string::npos)
      for (const std::string& name : names) ::unlink((dir / (name + tag)).c_str());
    throw;
  }
  for (const std::string& name : names) ::unlink((dir / (name + tag)).c_str());
  remove_dead_runs_staged_files(dir, names);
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

namespace {

// One material's triangles of a mesh with shared vertices: identical corners (position,
// normal, uv) become one vertex.
struct IndexedTriangles {
  std::vector<float> pos, nor, uv;
  std::vector<uint32_t> idx;
};

IndexedTriangles index_triangles(const Scene& mesh, uint32_t mat) {
  IndexedTriangles m;
  std::map<std::tuple<float, float, float, float, float, float, float, float>, uint32_t> seen;
  for (size_t t = 0; t < mesh.triangle_count(); ++t) {
    if (mesh.material[t] != mat) continue;
    for (int k = 0; k < 3; ++k) {
      const glm::vec3 &P = mesh.positions[3 * t + size_t(k)], &N = mesh.normals[3 * t + size_t(k)];
      const glm::vec2& T = mesh.uvs[3 * t + size_t(k)];
      auto key = std::make_tuple(P.x, P.y, P.z, N.x, N.y, N.z, T.x, T.y);
      auto [it, fresh] = seen.emplace(key, uint32_t(m.pos.size() / 3));
      if (fresh) {
        m.pos.insert(m.pos.end(), {P.x, P.y, P.z});
        m.nor.insert(m.nor.end(), {N.x, N.y, N.z});
        m.uv.insert(m.uv.end(), {T.x, T.y});
      }
      m.idx.push_back(it->second);
    }
  }
  return m;
}

// The primitive's accessors go into `bin`; m holds at least one triangle.
nlohmann::json primitive_json(const IndexedTriangles& m, uint32_t mat, BinWriter& bin) {
  size_t vcount = m.pos.size() / 3;
  glm::vec3 lo(m.pos[0], m.pos[1], m.pos[2]), hi = lo;
  for (size_t v = 0; v < vcount; ++v) {
    glm::vec3 q(m.pos[3 * v], m.pos[3 * v + 1], m.pos[3 * v + 2]);
    lo = glm::min(lo, q);
    hi = glm::max(hi, q);
  }
  nlohmann::json attrs;
  attrs["POSITION"] = bin.accessor(bin.view(m.pos.data(), m.pos.size() * 4, 34962), 5126, vcount, "VEC3",
                                   {{"min", {lo.x, lo.y, lo.z}}, {"max", {hi.x, hi.y, hi.z}}});
  attrs["NORMAL"] = bin.accessor(bin.view(m.nor.data(), m.nor.size() * 4, 34962), 5126, vcount, "VEC3");
  attrs["TEXCOORD_0"] = bin.accessor(bin.view(m.uv.data(), m.uv.size() * 4, 34962), 5126, vcount, "VEC2");
  int indices;
  if (vcount <= 65535) {
    std::vector<uint16_t> i16(m.idx.begin(), m.idx.end());
    indices = bin.accessor(bin.view(i16.data(), i16.size() * 2, 34963), 5123, i16.size(), "SCALAR");
  } else {
    indices = bin.accessor(bin.view(m.idx.data(), m.idx.size() * 4, 34963), 5125, m.idx.size(), "SCALAR");
  }
  return {{"attributes", attrs}, {"indices", indices}, {"material", mat}, {"mode", 4}};
}

nlohmann::json part_node(const ScenePart& part, size_t mesh) {
  nlohmann::json node = {{"name", part.name}, {"mesh", mesh}};
  if (part.translation != glm::vec3(0.0f))
    node["translation"] = {part.translation.x, part.translation.y, part.translation.z};
  if (part.rotation != glm::quat(1.0f, 0.0f, 0.0f, 0.0f))
    node["rotation"] = {part.rotation.x, part.rotation.y, part.rotation.z, part.rotation.w};
  if (part.scale != glm::vec3(1.0f)) node["scale"] = {part.scale.x, part.scale.y, part.scale.z};
  return node;
}

nlohmann::json camera_node(const Camera& c) {
  glm::vec3 f = glm::normalize(c.forward), right = glm::normalize(glm::cross(f, c.up)), up = glm::cross(right, f);
  glm::quat q = glm::quat_cast(glm::mat3(right, up, -f));
  return {{"name", "camera"},
          {"camera", 0},
          {"translation", {c.position.x, c.position.y, c.position.z}},
          {"rotation", {q.x, q.y, q.z, q.w}}};
}

nlohmann::json materials_json(const std::vector<Material>& materials) {
  nlohmann::json out = nlohmann::json::array();
  for (const Material& m : materials) {
    nlohmann::json pbr = {{"baseColorFactor", {m.base_color.r, m.base_color.g, m.base_color.b, m.base_color.a}},
                          {"metallicFactor", 0.0},
                          {"roughnessFactor", 1.0}};
    if (m.texture >= 0) pbr["baseColorTexture"] = {{"index", m.texture}};
    out.push_back({{"pbrMetallicRoughness", pbr}});
  }
  return out;
}

// images, samplers and textures into j; a .glb embeds the PNGs in `bin`, a .gltf names
// them as side files STEM_textureK.png.
void add_textures(const std::vector<Texture>& textures, bool glb, const std::string& stem, BinWriter& bin,
                  nlohmann::json& j, std::vector<std::pair<std::string, std::string>>& side_files) {
  nlohmann::json images = nlohmann::json::array(), texture_list = nlohmann::json::array(),
                 samplers = nlohmann::json::array();
  for (size_t i = 0; i < textures.size(); ++i) {
    const Texture& t = textures[i];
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
    texture_list.push_back({{"source", i}, {"sampler", i}});
  }
  j["images"] = images;
  j["samplers"] = samplers;
  j["textures"] = texture_list;
}

// The binary container: header, JSON chunk (space-padded), BIN chunk.
std::string glb_bytes(const nlohmann::json& j, const std::string& bin) {
  std::string json = j.dump();
  while (json.size() % 4) json.push_back(' ');
  auto u32 = [](std::string& s, uint32_t v) {
    for (int k = 0; k < 4; ++k) s.push_back(char((v >> (8 * k)) & 0xff));
  };
  std::string out;
  u32(out, 0x46546C67u);  // "glTF"
  u32(out, 2);
  u32(out, uint32_t(12 + 8 + json.size() + 8 + bin.size()));
  u32(out, uint32_t(json.size()));
  u32(out, 0x4E4F534Au);  // "JSON"
  out += json;
  u32(out, uint32_t(bin.size()));
  u32(out, 0x004E4942u);  // "BIN\0"
  out += bin;
  return out;
}

}  // namespace

void write_gltf(const SceneParts& scene, const std::string& path) {
  const bool glb = ends_with(path, ".glb");
  const std::string stem = std::filesystem::path(path).stem().string();
  BinWriter bin;
  nlohmann::json j;
  j["asset"] = {{"version", "2.0"}, {"generator", "sbn-make-scene"}};
  nlohmann::json meshes = nlohmann::json::array(), nodes = nlohmann::json::array(), roots = nlohmann::json::array();
  for (const ScenePart& part : scene.parts) {
    nlohmann::json prims = nlohmann::json::array();
    for (uint32_t mat = 0; mat < scene.materials.size(); ++mat) {
      IndexedTriangles m = index_triangles(part.mesh, mat);
      if (!m.idx.empty()) prims.push_back(primitive_json(m, mat, bin));
    }
    if (prims.empty()) continue;
    meshes.push_back({{"name", part.name}, {"primitives", prims}});
    roots.push_back(nodes.size());
    nodes.push_back(part_node(part, meshes.size() - 1));
  }
  if (scene.camera) {
    j["cameras"] = {{{"type", "perspective"}, {"perspective", {{"yfov", scene.camera->yfov}, {"znear", 0.01}}}}};
    roots.push_back(nodes.size());
    nodes.push_back(camera_node(*scene.camera));
  }
  std::vector<std::pair<std::string, std::string>> side_files;  // name, bytes (for .gltf)
  if (!scene.textures.empty()) add_textures(scene.textures, glb, stem, bin, j, side_files);
  while (bin.bytes.size() % 4) bin.bytes.push_back('\0');
  nlohmann::json buffer = {{"byteLength", bin.bytes.size()}};
  if (!glb) {
    buffer["uri"] = stem + ".bin";
    side_files.emplace_back(stem + ".bin", bin.bytes);
  }
  j["buffers"] = {buffer};
  j["bufferViews"] = bin.views;
  j["accessors"] = bin.accessors;
  j["materials"] = materials_json(scene.materials);
  j["meshes"] = meshes;
  j["nodes"] = nodes;
  j["scene"] = 0;
  j["scenes"] = {{{"nodes", roots}}};
  if (glb)
    write_file_atomically(path, glb_bytes(j, bin.bytes));
  else
    write_gltf_with_side_files(path, j, side_files);
}

}  // namespace sbn::render
