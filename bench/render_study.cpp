// sbn-render-study: the statistics of bench/render_study.sh in one process. For one scene
// and each environment map it renders the reference (the environment quadrature) and a
// finer check reference (to measure the reference's own error), then every set and size
// as stored, under R random global rotations, and under R per-pixel rotation seeds, and
// appends one CSV row per image: its SSIM and RMSE against the reference. The scene and
// BVH are uploaded once and the pipelines compiled once for all maps, which is what makes
// thousands of images affordable.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli/args.h"
#include "cli/device_options.h"
#include "render/gltf.h"
#include "render/reference.h"
#include "render/renderer.h"
#include "render/ssim.h"
#include "render/variants.h"
#include "sets/named_sets.h"
#include "study_inputs.h"

namespace {

// sbn and every rendered set of src/sets/named_sets.def.
std::string default_sets() { return "sbn," + sbn::joined(sbn::rendered_set_methods(), ","); }

const std::string kHelp =
    "usage: sbn-render-study --scene S --env A.exr,B.exr,... --out results.csv [options]\n"
    "\n"
    "  --sets A,B,...            default " +
    default_sets() +
    "\n"
    "  --sizes 16,32,...         default 16,32,64,128,256 (each must be built: sbn-render --list-tables)\n"
    "  --rotations R             global rotations and per-pixel seeds per case (default 16)\n"
    "  --width W --height H      default 64 x 64\n"
    "  --reference-directions K  default 16384; the check reference has 4 K and 4 x 4 sub-texels\n"
    "  --exposure X              tone mapping for SSIM (default 1)\n"
    "  --frame T                 progressive sets: frame T of K = n directions a frame, the aligned\n"
    "                            block [T n, (T + 1) n) instead of the first n points\n"
    "Appends rows scene,env,regime,set,n,rotation,ssim,rmse,seconds (regime: stored, global,\n"
    "pixel, or reference-check) to the CSV, with a header if the file is new.\n";

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

using Variants = std::vector<std::pair<const sbn::render::TableVariant*, uint32_t>>;

// What every image of the study shares.
struct StudySettings {
  Variants variants;  // (variant, directions): a progressive set's one table serves every size as a prefix
  uint32_t rotations = 16;
  uint32_t frame = 0;
  float exposure = 1.0f;
  sbn::render::RenderOptions base;
  sbn::render::QuadratureParams reference, check;
};

// The CSV rows of one scene and environment.
struct Rows {
  std::ofstream& out;
  const std::string& scene;
  std::string env;
  void row(const char* regime, const std::string& set, uint32_t n, uint32_t rotation, const sbn::render::Comparison& c,
           double seconds) {
    char line[256];
    std::snprintf(line, sizeof line, "%s,%s,%s,%s,%u,%u,%.6f,%.6g,%.4f\n", scene.c_str(), env.c_str(), regime,
                  set.c_str(), n, rotation, c.ssim, c.rmse, seconds);
    out << line;
    out.flush();
  }
};

// One image against the reference: its row, with the time it took to render.
void measure(sbn::render::Renderer& renderer, Rows& rows, const char* regime, const sbn::render::TableVariant& v,
             const sbn::render::RenderOptions& o, uint32_t rotation, const sbn::render::Image& reference,
             float exposure) {
  auto t0 = std::chrono::steady_clock::now();
  sbn::render::Image image = renderer.render(v, o).image;
  const double seconds = seconds_since(t0);
  rows.row(regime, v.set, o.sample_count ? o.sample_count : v.n, rotation,
           sbn::render::compare(image, reference, exposure), seconds);
}

// The reference, its check against a finer one, then every variant stored and rotated.
void study_environment(sbn::render::Renderer& renderer, Rows& rows, const sbn::render::Image& env,
                       const StudySettings& st) {
  using namespace sbn::render;
  renderer.set_environment(env);
  auto t0 = std::chrono::steady_clock::now();
  Image reference = renderer.render(environment_quadrature(env, st.reference), st.base).image;
  const double reference_seconds = seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  Image fine = renderer.render(environment_quadrature(env, st.check), st.base).image;
  rows.row("reference-check", "reference", st.reference.directions, 0, compare(reference, fine, st.exposure),
           reference_seconds);
  std::fprintf(stderr, "sbn-render-study: %s / %s: reference %.1f s, check %.1f s\n", rows.scene.c_str(),
               rows.env.c_str(), reference_seconds, seconds_since(t0));
  for (const auto& [v, n] : st.variants) {
    RenderOptions o = st.base;
    o.sample_count = v->progressive ? n : 0;
    if (v->progressive) o.first_sample = st.frame * n;
    measure(renderer, rows, "stored", *v, o, 0, reference, st.exposure);
    o.rotate = true;
    for (uint32_t r = 1; r <= st.rotations; ++r) {
      o.seed = r;
      o.global_rotation = true;
      measure(renderer, rows, "global", *v, o, r, reference, st.exposure);
      o.global_rotation = false;
      measure(renderer, rows, "pixel", *v, o, r, reference, st.exposure);
    }
  }
  std::fprintf(stderr, "sbn-render-study: %s / %s done\n", rows.scene.c_str(), rows.env.c_str());
}

int study(int argc, char** argv) {
  using namespace sbn;
  using namespace sbn::render;
  std::set<std::string> options = {
      "scene",    "env",  "out", "sets", "sizes", "rotations", "width", "height", "reference-directions",
      "exposure", "frame"};
  std::set<std::string> flags = {"help"};
  add_device_options(options, flags);
  Args args(argc, argv, options, flags);
  if (answered_help_or_devices(args, kHelp.c_str())) return 0;
  for (const char* required : {"scene", "env", "out"})
    if (!args.has(required)) throw UsageError(std::string("--") + required + " is required (see --help)");
  const std::vector<std::string> sets = split_list(args.get("sets", default_sets()));
  const std::vector<uint32_t> sizes = args.integer_list("sizes", "16,32,64,128,256", 1, 1u << 20);
  StudySettings st;
  for (const std::string& set : sets)
    for (uint32_t n : sizes) st.variants.push_back({&find_variant(set, n), n});  // unknown ones fail before rendering
  st.rotations = uint32_t(args.integer("rotations", 16, 1, 100000));
  st.base.width = uint32_t(args.integer("width", 64, 16, 4096));
  st.base.height = uint32_t(args.integer("height", 64, 16, 4096));
  st.reference.directions = uint32_t(args.integer("reference-directions", 16384, 1, 1u << 22));
  st.check.directions = 4 * st.reference.directions;
  st.check.subsamples = 4;
  st.exposure = float(args.number("exposure", 1.0, 0.0, 1e6));
  st.frame = uint32_t(args.integer("frame", 0, 0, 1u << 20));
  for (const auto& [v, n] : st.variants)
    if (v->progressive && (uint64_t(st.frame) + 1) * n > v->n)
      throw UsageError("--frame " + std::to_string(st.frame) + ": " + v->name + " holds " + std::to_string(v->n / n) +
                       " frames of " + std::to_string(n));
  bench::StudyInputs in = bench::load_study_inputs(args);
  std::ofstream out = bench::open_rows(args.get("out", ""), "scene,env,regime,set,n,rotation,ssim,rmse,seconds");
  DeviceSession session = open_device(args);
  Renderer renderer(*session.device, in.scene, in.envs.front().second);
  for (const auto& [name, env] : in.envs) {
    Rows rows{out, in.scene_name, name};
    study_environment(renderer, rows, env, st);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return sbn::run_tool("sbn-render-study", study, argc, argv); }
