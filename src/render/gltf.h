#pragma once
// glTF 2.0 in and out. Loading uses tinygltf (.gltf with external or data-URI buffers and
// images, and .glb); writing is this project's own small writer for the shipped scene.
#include <string>

#include "render/scene.h"

namespace sbn::render {

// Loads the default scene (or every root node when the file names none): triangle
// primitives (TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN; others are skipped) of every mesh
// under node transforms (matrix or TRS), with POSITION, NORMAL (flat normals when absent),
// TEXCOORD_n of the base colour texture, baseColorFactor and baseColorTexture (8- or 16-bit
// PNG/JPEG, REPEAT or CLAMP_TO_EDGE wrap). The camera is the first perspective camera met
// in node order. Throws std::runtime_error with a one-line "PATH: problem" message.
Scene load_gltf(const std::string& path);

// Writes `scene` as glTF 2.0: `path` ending in .glb gives one binary file; otherwise
// path (JSON), a .bin buffer beside it, and one PNG per texture (named after the stem).
// One mesh per part (a primitive per material), the part's TRS on its node, the camera as
// a node if present.
// Output is deterministic (same scene, same bytes).
void write_gltf(const SceneParts& scene, const std::string& path);
// A flat scene as one mesh under an identity node.
void write_gltf(const Scene& scene, const std::string& path);

}  // namespace sbn::render
