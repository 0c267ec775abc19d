// libFuzzer target: the glTF scene loader (tinygltf, then the project's range-checked
// Reader) on arbitrary bytes. It must never crash or read out of bounds: every bad file is
// a std::runtime_error "PATH: problem", and every accepted scene has triangles.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>

#include "render/gltf.h"

namespace {

// One scratch directory per fuzzing process: load_gltf reads a path, and relative URIs
// resolve next to it (so a mutated input can name only files that are not there).
const std::string& scratch() {
  static const std::string dir = [] {
    std::string base = std::getenv("TMPDIR") ? std::getenv("TMPDIR") : "/tmp";
    std::string t = base + "/sbn-fuzz-gltf-XXXXXX";
    if (!mkdtemp(t.data())) std::abort();
    return t;
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  bool glb = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
  const std::string path = scratch() + (glb ? "/in.glb" : "/in.gltf");
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f || std::fwrite(data, 1, size, f) != size || std::fclose(f) != 0) std::abort();
  try {
    sbn::render::Scene scene = sbn::render::load_gltf(path);
    if (scene.triangle_count() == 0) std::abort();  // load_gltf promises triangles
  } catch (const std::runtime_error& e) {
    if (std::string(e.what()).rfind(path + ": ", 0) != 0) std::abort();  // one line naming the file
  }
  return 0;
}
