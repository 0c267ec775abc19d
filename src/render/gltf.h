#pragma once
// glTF 2.0 in and out. Loading uses tinygltf (.gltf with external or data-URI buffers and
// images, and .glb); writing is this project's own small writer for the shipped scene.
#include <cstdint>
#include <string>

#include "render/scene.h"

namespace sbn::render {

// What a glTF file may make the loader do: limits checked against the sizes a file
// declares before memory is allocated for them (a 1.5 KB file can otherwise ask for 2^40
// node instances or 4 GB of texture), and the one folder its URIs may name.
struct GltfLoadOptions {
  // Buffer and image URIs resolve inside this folder (symlinks included, checked by the
  // kernel with RESOLVE_BENEATH); empty means the model's own folder. The model must lie
  // inside it. URIs are relative: an absolute path or one that leaves the root is refused.
  std::string asset_root;
  uint64_t max_file_bytes = uint64_t(1) << 30;  // the glTF file, each buffer or image file, each data: URI
  uint64_t max_pixels = uint64_t(1) << 26;      // width x height of one texture (8192 x 8192)
  uint64_t max_triangles = uint64_t(1) << 24;   // triangles after instancing (16.8 M, ~1.7 GB)
  uint64_t max_instances = uint64_t(1) << 20;   // node visits: a node DAG multiplies them
};

// Loads the default scene (or every root node when the file names none): triangle
// primitives (TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN; others are skipped) of every mesh
// under node transforms (matrix or TRS), with POSITION, NORMAL (flat normals when absent),
// TEXCOORD_n of the base colour texture, baseColorFactor and baseColorTexture (8- or 16-bit
// PNG/JPEG, REPEAT or CLAMP_TO_EDGE wrap). The camera is the first perspective camera met
// in node order. Throws std::runtime_error with a one-line "PATH: problem" message, also
// for a limit of `options` exceeded (the message names the limit), JSON nested deeper than
// util/json_guard.h allows, a negative size or offset, and non-finite texture coordinates,
// transforms, colours or camera. Only regular files are read (a FIFO is refused).
Scene load_gltf(const std::string& path, const GltfLoadOptions& options = {});

// Writes `scene` as glTF 2.0: `path` ending in .glb gives one binary file; otherwise
// path (JSON), a .bin buffer beside it, and one PNG per texture (named after the stem).
// One mesh per part (a primitive per material), the part's TRS on its node, the camera as
// a node if present.
// Output is deterministic (same scene, same bytes).
void write_gltf(const SceneParts& scene, const std::string& path);
// A flat scene as one mesh under an identity node.
void write_gltf(const Scene& scene, const std::string& path);

}  // namespace sbn::render
