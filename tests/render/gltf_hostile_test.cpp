// The glTF loader against hostile files: deep JSON, URIs that leave the model's folder,
// node DAGs, declared sizes far above the bytes, the JPEG that overflowed stb_image, FIFOs,
// non-finite and negative values. Each must end in a one-line "PATH: problem" error, fast.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include "support/kill_at_fault.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>

#include "render/gltf.h"
#include "render/render_fixtures.h"
#include "render/scene.h"
#include "util/fault_point.h"

namespace sbn::render::test {
namespace {

void expect_error(const std::string& path, const std::string& part, const GltfLoadOptions& o = {}) {
  try {
    load_gltf(path, o);
    ADD_FAILURE() << path << " loaded; expected an error with '" << part << "'";
  } catch (const std::runtime_error& e) {
    std::string m = e.what();
    EXPECT_EQ(m.rfind(path + ": ", 0), 0u) << m;
    EXPECT_NE(m.find(part), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
}

SceneParts textured_triangle_parts() {
  SceneParts parts;
  Texture t;
  t.width = t.height = 2;
  t.rgba8 = {0xff0000ffu, 0xff00ff00u, 0xffff0000u, 0xffffffffu};
  parts.textures.push_back(t);
  parts.materials.push_back({glm::vec4(1.0f), 0});
  ScenePart p;
  p.name = "tri";
  glm::vec3 pos[3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, nor[3] = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  glm::vec2 uv[3] = {{0, 0}, {1, 0}, {0, 1}};
  p.mesh.add_triangle(pos, nor, uv, 0);
  parts.parts.push_back(p);
  return parts;
}

// One textured triangle: s.gltf, s.bin and s_texture0.png written by the project's writer.
std::string textured_triangle(const Scratch& dir) {
  write_gltf(textured_triangle_parts(), dir / "s.gltf");
  return dir / "s.gltf";
}

nlohmann::json read_json(const std::string& path) { return nlohmann::json::parse(read_bytes(path)); }
void write_json(const std::string& path, const nlohmann::json& j) { write_bytes(path, j.dump()); }

TEST(GltfHostile, DeepJsonNestingIsRefusedBeforeTheParser) {
  Scratch dir;
  std::string deep = R"({"asset": {"version": "2.0"}, "extras": )";
  for (int i = 0; i < 20000; ++i) deep += "[";
  for (int i = 0; i < 20000; ++i) deep += "]";
  write_bytes(dir / "deep.gltf", deep + "}");
  expect_error(dir / "deep.gltf", "JSON nests deeper than 128 levels");
  // Brackets inside strings are text, not nesting.
  std::string path = textured_triangle(dir);
  nlohmann::json j = read_json(path);
  j["extras"] = std::string(5000, '[');
  write_json(path, j);
  EXPECT_EQ(load_gltf(path).triangle_count(), 1u);
}

TEST(GltfHostile, UrisStayInsideTheModelsFolder) {
  Scratch dir;
  std::string path = textured_triangle(dir);
  std::filesystem::create_directories(dir / "sub");
  std::filesystem::copy_file(dir / "s.bin", dir / "sub/s.bin");
  std::filesystem::rename(dir / "s.gltf", dir / "sub/s.gltf");
  std::filesystem::rename(dir / "s_texture0.png", dir / "sub/s_texture0.png");
  const std::string model = dir / "sub/s.gltf";
  EXPECT_EQ(load_gltf(model).triangle_count(), 1u);
  nlohmann::json j = read_json(model);
  for (const std::string uri : {"../s.bin", "%2e%2e/s.bin", "./../sub/../../s.bin", "%2E%2E%2Fs.bin"}) {
    j["buffers"][0]["uri"] = uri;
    write_json(model, j);
    expect_error(model, "leads out of the model's folder");
  }
  j["buffers"][0]["uri"] = dir / "s.bin";  // absolute
  write_json(model, j);
  expect_error(model, "is an absolute path");
  // A symlink inside the folder that points out of it.
  std::filesystem::create_symlink(dir / "s.bin", dir / "sub/link.bin");
  j["buffers"][0]["uri"] = "link.bin";
  write_json(model, j);
  expect_error(model, "through a symlink");
  // The image URI is confined the same way.
  j["buffers"][0]["uri"] = "s.bin";
  j["images"][0]["uri"] = "../s_texture0.png";
  std::filesystem::copy_file(dir / "sub/s_texture0.png", dir / "s_texture0.png");
  write_json(model, j);
  expect_error(model, "leads out of the model's folder");
  // A wider root, named by the caller, lets "../" in.
  GltfLoadOptions wide;
  wide.asset_root = dir / "";
  EXPECT_EQ(load_gltf(model, wide).triangle_count(), 1u);
  // But not beyond it.
  j["images"][0]["uri"] = "../../etc/passwd";
  write_json(model, j);
  expect_error(model, "leads out of the model's folder", wide);
}

TEST(GltfHostile, RelativeUrisDoNotFallBackToTheWorkingDirectory) {
  Scratch dir;
  std::string path = textured_triangle(dir);
  std::filesystem::create_directories(dir / "elsewhere");
  std::filesystem::rename(dir / "s.gltf", dir / "elsewhere/s.gltf");
  std::filesystem::rename(dir / "s_texture0.png", dir / "elsewhere/s_texture0.png");
  const auto cwd = std::filesystem::current_path();
  std::filesystem::current_path(dir / "");  // s.bin is here, not beside the model
  expect_error(dir / "elsewhere/s.gltf", "not a readable glTF file");
  std::filesystem::current_path(cwd);
}

TEST(GltfHostile, DataUrisAndDeclaredBufferSizesAreBounded) {
  Scratch dir;
  std::string path = textured_triangle(dir);
  nlohmann::json j = read_json(path);
  j["buffers"][0]["byteLength"] = uint64_t(3) << 30;  // 3 GiB declared
  write_json(path, j);
  expect_error(path, "more than the limit of 1073741824 (--max-file-bytes)");
  j = read_json(path);
  j["buffers"][0]["byteLength"] = 3000;
  j["buffers"][0]["uri"] = "data:application/octet-stream;base64," + std::string(4000, 'A');
  write_json(path, j);
  GltfLoadOptions small;  // a data: URI lies inside the file: the file's limit bounds it first
  small.max_file_bytes = 2048;
  expect_error(path, "more than the limit of 2048 (--max-file-bytes)", small);
}

TEST(GltfHostile, BufferFilesAboveTheLimitAreNotRead) {
  Scratch dir;
  std::string path = textured_triangle(dir);
  write_bytes(dir / "s.bin", read_bytes(dir / "s.bin") + std::string(1 << 20, '\0'));
  GltfLoadOptions o;
  o.max_file_bytes = 1 << 19;  // above the .gltf, below the grown .bin
  expect_error(path,
               "URI 's.bin' is " + std::to_string(std::filesystem::file_size(dir / "s.bin")) +
                   " bytes, more than the limit of 524288 (--max-file-bytes)",
               o);
}

TEST(GltfHostile, NodeDagIsBoundedAndSaysTheBound) {
  Scratch dir;
  std::string path = textured_triangle(dir);
  nlohmann::json j = read_json(path);
  nlohmann::json nodes = nlohmann::json::array();
  for (int i = 0; i < 40; ++i) {
    nlohmann::json n = {{"mesh", 0}};
    if (i + 1 < 40) n["children"] = {i + 1, i + 1};  // no cycle, 2^40 instances
    nodes.push_back(n);
  }
  j["nodes"] = nodes;
  j["scenes"] = {{{"nodes", {0}}}};
  write_json(path, j);
  GltfLoadOptions few;
  few.max_triangles = 1000;
  expect_error(path, "the scene instances more than 1000 triangles (the limit; --max-triangles raises it)", few);
  // Without a mesh the default bound on node visits ends the walk (it used to run forever).
  for (auto& n : j["nodes"]) n.erase("mesh");
  write_json(path, j);
  auto t0 = std::chrono::steady_clock::now();
  expect_error(path, "more than 1048576 node instances (the limit; --max-instances raises it)");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 10.0);
}

TEST(GltfHostile, DeclaredImageSizeIsCheckedBeforeDecoding) {
  Scratch dir;
  std::string path = textured_triangle(dir);
  // A PNG whose header declares 65536 x 65536 RGBA pixels (16 GiB) in 57 bytes.
  std::string png = read_bytes(dir / "s_texture0.png");
  ASSERT_EQ(png.substr(12, 4), "IHDR");
  std::string huge = png.substr(0, 33);
  for (int k : {16, 20}) {
    huge[size_t(k)] = 0;
    huge[size_t(k) + 1] = 1;
    huge[size_t(k) + 2] = 0;
    huge[size_t(k) + 3] = 0;
  }
  uint32_t crc = 0xffffffffu;  // the chunk CRC over type and data, so libpng reads on to the size
  for (size_t i = 12; i < 29; ++i) {
    crc ^= uint8_t(huge[i]);
    for (int b = 0; b < 8; ++b) crc = crc & 1 ? (crc >> 1) ^ 0xedb88320u : crc >> 1;
  }
  crc ^= 0xffffffffu;
  for (int k = 0; k < 4; ++k) huge[size_t(29 + k)] = char(crc >> (24 - 8 * k));
  write_bytes(dir / "s_texture0.png", huge + png.substr(33));
  expect_error(path, "PNG declares 65536 x 65536 pixels, more than the limit of 67108864 (--max-pixels)");
  GltfLoadOptions tiny;
  tiny.max_pixels = 3;
  write_bytes(dir / "s_texture0.png", png);
  expect_error(path, "PNG declares 2 x 2 pixels, more than the limit of 3 (--max-pixels)", tiny);
}

TEST(GltfHostile, JpegThatOverflowedStbIsRefused) {
  Scratch dir;
  std::string path = textured_triangle(dir);
  std::string jpeg = "\xFF\xD8\xFF\xC4\x10\x03\x13" + std::string(15, '\xFF');
  ASSERT_EQ(jpeg.size(), 22u);
  write_bytes(dir / "s_texture0.png", jpeg);
  expect_error(path, "corrupt JPEG");
}

TEST(GltfHostile, FifosAreRefusedNotWaitedOn) {
  Scratch dir;
  std::string path = textured_triangle(dir);
  std::filesystem::remove(dir / "s.bin");
  ASSERT_EQ(::mkfifo((dir / "s.bin").c_str(), 0600), 0);
  expect_error(path, "URI 's.bin' is not a regular file");
  ASSERT_EQ(::mkfifo((dir / "f.gltf").c_str(), 0600), 0);
  expect_error(dir / "f.gltf", "the file is not a regular file");
}

TEST(GltfHostile, NonFiniteAndNegativeValuesAreRefused) {
  Scratch dir;
  std::string path = textured_triangle(dir);
  const nlohmann::json good = read_json(path);
  // NaN texture coordinates: patch the TEXCOORD_0 floats in the .bin.
  {
    int acc = good["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"];
    int view = good["accessors"][acc]["bufferView"];
    size_t at = good["bufferViews"][view]["byteOffset"];
    std::string bin = read_bytes(dir / "s.bin"), keep = bin;
    float nan = std::numeric_limits<float>::quiet_NaN();
    std::memcpy(&bin[at], &nan, 4);
    write_bytes(dir / "s.bin", bin);
    expect_error(path, "TEXCOORD_0 holds a value that is not finite");
    write_bytes(dir / "s.bin", keep);
  }
  nlohmann::json j = good;
  j["nodes"].push_back({{"camera", 0}, {"translation", {1e39, 0, 0}}});
  j["cameras"] = {{{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.01}}}}};
  j["scenes"][0]["nodes"].push_back(j["nodes"].size() - 1);
  write_json(path, j);
  expect_error(path, "has a transform that is not finite");
  j = good;
  j["bufferViews"][0]["byteOffset"] = -4;
  write_json(path, j);
  expect_error(path, "bufferViews[0].byteOffset must be a whole number, not negative: -4");
  j = good;
  j["materials"][0]["pbrMetallicRoughness"]["baseColorFactor"] = {1, -1, 1, 1};
  write_json(path, j);
  expect_error(path, "baseColorFactor is negative or not finite");
}

// sbn-make-scene killed while it replaces a .gltf and its side files: whatever the moment,
// the .gltf in place loads, as the old scene or the new one.
TEST(GltfWrite, AKillAtAnyStepLeavesASceneThatLoads) {
  Scratch dir;
  const std::string path = textured_triangle(dir);
  const size_t old_triangles = load_gltf(path).triangle_count(), new_triangles = demo_scene().triangle_count();
  for (const char* step : {"scene-interim", "scene-side-files", "scene-final"}) {
    const int status = sbn::test::run_killed_at(step, [&] { write_gltf(demo_scene_parts(), path); });
    ASSERT_TRUE(status >= 0 && WIFSIGNALED(status)) << step;
    size_t got = load_gltf(path).triangle_count();
    EXPECT_TRUE(got == old_triangles || got == new_triangles) << "killed at " << step << ": " << got << " triangles";
    write_gltf(textured_triangle_parts(), path);  // back to the old scene for the next kill
  }
  write_gltf(demo_scene_parts(), path);
  EXPECT_EQ(load_gltf(path).triangle_count(), new_triangles);
  size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir / "")) files += e.is_regular_file();
  EXPECT_EQ(files, 3u);  // s.gltf, s.bin, s_texture0.png: the dead runs' staged files are gone
}

}  // namespace
}  // namespace sbn::render::test
