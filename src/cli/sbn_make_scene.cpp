// sbn-make-scene: writes the shipped demo scene (scenes/shadows.gltf + .bin + texture PNG,
// or one .glb). Deterministic: the committed files are this tool's output.
#include <cstdio>
#include <string>

#include "cli/args.h"
#include "render/gltf.h"
#include "render/scene.h"

namespace {

const char* kHelp =
    "usage: sbn-make-scene --out scenes/shadows.gltf|.glb [--no-camera] [--sphere SEGMENTS]\n"
    "Writes the demo scene: a checker-textured ground plane with a sphere, a box, a torus and\n"
    "a column that shadow each other, and a camera (--no-camera leaves it out, so renderers\n"
    "frame the scene themselves). --sphere S writes instead one grey UV sphere of S segments\n"
    "and S/2 rings (S = 128: 16,128 triangles), no camera: the convex scene of docs/rendering.md.\n";

int run(int argc, char** argv) {
  sbn::Args args(argc, argv, {"out", "sphere"}, {"help", "no-camera"});
  if (args.has("help")) {
    std::fputs(kHelp, stdout);
    return 0;
  }
  if (!args.has("out")) throw sbn::UsageError("--out FILE is required");
  sbn::render::SceneParts scene;
  if (args.has("sphere")) {
    const uint32_t segments = uint32_t(args.integer("sphere", 128, 4, 4096));
    scene.materials.push_back({glm::vec4(0.7f, 0.7f, 0.7f, 1.0f), -1});
    sbn::render::ScenePart part;
    part.name = "sphere";
    sbn::render::add_uv_sphere(part.mesh, glm::mat4(1.0f), 0, segments, segments / 2);
    scene.parts.push_back(std::move(part));
  } else {
    scene = sbn::render::demo_scene_parts();
    if (args.has("no-camera")) scene.camera.reset();
  }
  sbn::render::write_gltf(scene, args.get("out", ""));
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return sbn::run_cli("sbn-make-scene", run, argc, argv); }
