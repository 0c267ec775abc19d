// sbn-render: renders a glTF scene lit by an equirectangular environment map with N
// directions of one baked point set (QMC, docs/rendering.md). Writes PREFIX.exr (linear)
// and PREFIX.png (tone-mapped).
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <set>
#include <string>

#include "cli/args.h"
#include "cli/device_options.h"
#include "render/gltf.h"
#include "render/image.h"
#include "render/output_pair.h"
#include "render/reference.h"
#include "render/renderer.h"
#include "render/variants.h"
#include "sets/named_sets.h"

namespace {

std::string help() {
  return "usage: sbn-render --scene S.gltf|S.glb --env E.exr --out PREFIX [options]\n"
         "\n"
         "Renders L = albedo/pi * (4 pi/N) * sum_k Lenv(w_k) V(p, w_k) max(0, n.w_k) per pixel over\n"
         "the N directions of a baked table, and writes PREFIX.exr (linear RGB float) and\n"
         "PREFIX.png (tone-mapped). Prints one summary line.\n"
         "\n"
         "  --samples N          directions: a size the build made tables for (default 32)\n"
         "  --set S              sbn (default), " +
         sbn::joined(sbn::rendered_set_methods()) +
         ", or\n"
         "                       sbn-progressive: the first N points of one progressive table, any N\n"
         "                       up to its size (docs/progressive.md)\n"
         "  --frame T            sbn-progressive: frame T of a renderer taking N directions a frame,\n"
         "                       the aligned block of points [T N, (T + 1) N); N a power of two\n"
         "  --reference          the reference: a quadrature of the environment map itself\n"
         "                       (every texel, bright ones split into sub-texels; docs/rendering.md)\n"
         "  --reference-directions K  its directions (default 16384)\n"
         "  --reference-subsamples S  sub-texels per texel side (default 2)\n"
         "  --width W --height H image size (default 256 x 256)\n"
         "  --rotate             rotate the set randomly per pixel (seeded, reproducible)\n"
         "  --global-rotation    rotate the set by one random rotation for the whole image\n"
         "  --seed S             rotation seed (default 1)\n"
         "  --env-intensity X    scales the environment (default 1)\n"
         "  --exposure X         PNG exposure before tone mapping (default 1)\n"
         "  --full-pipeline      no specialisation: visibility rays and texture fetches on\n"
         "                       whatever the scene holds (for comparisons)\n"
         "  --list-tables        print the tables this build has and exit\n"
         "\n"
         "Limits on what the input files may ask for (checked before memory is allocated;\n"
         "docs/robustness.md):\n"
         "  --asset-root DIR     buffer and image URIs may name files anywhere inside DIR\n"
         "                       (default: the scene's own folder; absolute URIs never)\n"
         "  --max-file-bytes B   the glTF file and each buffer or image file (default 2^30, at most 2^32 - 1)\n"
         "  --max-pixels P       width x height of a texture or of the environment (default 2^26)\n"
         "  --max-triangles T    triangles after instancing (default 2^24)\n"
         "  --max-instances K    node instances of the scene's node tree (default 2^20)\n";
}

using namespace sbn;
using namespace sbn::render;
using Clock = std::chrono::steady_clock;

const std::set<std::string> kOptions = {"scene",
                                        "env",
                                        "out",
                                        "samples",
                                        "frame",
                                        "set",
                                        "width",
                                        "height",
                                        "seed",
                                        "env-intensity",
                                        "exposure",
                                        "samples-per-dispatch",
                                        "reference-directions",
                                        "reference-subsamples",
                                        "asset-root",
                                        "max-file-bytes",
                                        "max-pixels",
                                        "max-triangles",
                                        "max-instances"};
const std::set<std::string> kFlags = {"help", "reference", "rotate", "global-rotation", "full-pipeline", "list-tables"};

void list_tables() {
  for (const TableVariant& v : table_variants())
    std::printf("%-24s %-10s N=%-5u %s  %s\n", v.name, v.set, v.n, v.in_buffer ? "storage buffer" : "const array",
                v.header);
}

// What one run renders: the reference quadrature (table null) or a table's directions.
struct RenderRequest {
  const TableVariant* table = nullptr;
  QuadratureParams quadrature;
  RenderOptions options;
  float exposure = 1.0f;
  std::string prefix;
};

// --frame T: the aligned block [T K, (T + 1) K) of a progressive table, K = --samples.
void apply_frame(const Args& args, const TableVariant* table, RenderOptions& ro) {
  if (!table || !table->progressive) throw UsageError("--frame needs --set sbn-progressive");
  const uint32_t k = ro.sample_count;
  if ((k & (k - 1)) != 0) throw UsageError("--frame: --samples must be a power of two (aligned blocks)");
  const uint64_t frame = uint64_t(args.integer("frame", 0, 0, UINT32_MAX));
  if ((frame + 1) * k > table->n)
    throw UsageError("--frame " + std::to_string(frame) + ": " + std::string(table->name) + " holds " +
                     std::to_string(table->n / k) + " frames of " + std::to_string(k));
  ro.first_sample = uint32_t(frame * k);
}

RenderRequest parse_request(const Args& args) {
  for (const char* required : {"scene", "env", "out"})
    if (!args.has(required)) throw UsageError(std::string("--") + required + " is required (see --help)");
  const bool reference = args.has("reference");
  if (reference && (args.has("samples") || args.has("set")))
    throw UsageError("--reference fixes the directions; drop --samples and --set");
  if (reference && (args.has("rotate") || args.has("global-rotation")))
    throw UsageError("--reference cannot be rotated (its directions carry the map's radiance)");
  if (!reference && (args.has("reference-directions") || args.has("reference-subsamples")))
    throw UsageError("--reference-directions and --reference-subsamples need --reference");
  RenderRequest q;
  q.quadrature.directions = uint32_t(args.integer("reference-directions", q.quadrature.directions, 1, 1u << 22));
  q.quadrature.subsamples = uint32_t(args.integer("reference-subsamples", q.quadrature.subsamples, 1, 16));
  q.table =
      reference ? nullptr : &find_variant(args.get("set", "sbn"), uint32_t(args.integer("samples", 32, 1, 1u << 20)));
  RenderOptions& ro = q.options;
  ro.width = uint32_t(args.integer("width", 256, 1, 16384));
  ro.height = uint32_t(args.integer("height", 256, 1, 16384));
  if (args.has("rotate") && args.has("global-rotation"))
    throw UsageError("--rotate and --global-rotation exclude each other");
  ro.rotate = args.has("rotate") || args.has("global-rotation");
  ro.global_rotation = args.has("global-rotation");
  ro.seed = uint32_t(args.integer("seed", 1, 0, UINT32_MAX));
  ro.env_intensity = float(args.number("env-intensity", 1.0, 0.0, 1e6));
  ro.samples_per_dispatch = uint32_t(args.integer("samples-per-dispatch", 0, 0, 1u << 20));
  if (q.table && q.table->progressive) ro.sample_count = uint32_t(args.integer("samples", 32, 1, 1u << 20));
  if (args.has("frame")) apply_frame(args, q.table, ro);
  q.exposure = float(args.number("exposure", 1.0, 0.0, 1e6));
  q.prefix = args.get("out", "");
  check_output_prefix(q.prefix);  // before a render that can take minutes
  return q;
}

GltfLoadOptions parse_limits(const Args& args) {
  GltfLoadOptions limits;
  limits.asset_root = args.get("asset-root", "");
  limits.max_file_bytes = uint64_t(args.integer("max-file-bytes", limits.max_file_bytes, 1, UINT32_MAX));
  limits.max_pixels = uint64_t(args.integer("max-pixels", limits.max_pixels, 1, uint64_t(1) << 32));
  limits.max_triangles = uint64_t(args.integer("max-triangles", limits.max_triangles, 1, uint64_t(1) << 32));
  limits.max_instances = uint64_t(args.integer("max-instances", limits.max_instances, 1, uint64_t(1) << 32));
  return limits;
}

struct Rendered {
  RenderResult result;
  std::string name;  // what the summary calls the directions
  std::string path;  // how they reached the shader
  uint32_t n = 0;    // directions
};

Rendered render_reference(Renderer& renderer, const Image& env, const RenderRequest& q) {
  Rendered out;
  auto q0 = Clock::now();
  Quadrature quadrature = environment_quadrature(env, q.quadrature);
  const double quadrature_seconds = std::chrono::duration<double>(Clock::now() - q0).count();
  out.result = renderer.render(quadrature, q.options);
  out.n = quadrature.size();
  out.name = "reference";
  out.path = "quadrature " + std::to_string(q.quadrature.subsamples) + "x" + std::to_string(q.quadrature.subsamples) +
             " sub-texels, built in " + std::to_string(quadrature_seconds).substr(0, 5) + " s";
  return out;
}

Rendered render_table(Renderer& renderer, const RenderRequest& q) {
  const TableVariant& table = *q.table;
  const RenderOptions& ro = q.options;
  Rendered out;
  out.result = renderer.render(table, ro);
  out.n = ro.sample_count ? ro.sample_count : table.n;
  out.name = !table.progressive ? std::string(table.name)
             : ro.first_sample  ? std::string(table.name) + " frame " + std::to_string(ro.first_sample / out.n) +
                                     " of " + std::to_string(out.n)
                               : std::string(table.name) + " first " + std::to_string(out.n);
  out.path = table.in_buffer ? "storage buffer" : "const array";
  return out;
}

void print_summary(const Rendered& r, const RenderRequest& q, const Scene& scene, const Renderer& renderer,
                   const std::string& device, double wall) {
  const RenderOptions& ro = q.options;
  const std::string rotation =
      !ro.rotate
          ? ""
          : (ro.global_rotation ? ", one rotation seed " : ", rotated per pixel seed ") + std::to_string(ro.seed);
  std::printf(
      "sbn-render: %s (%s, N=%u) %ux%u%s; %zu triangles, %zu BVH nodes; %s; camera %s; %s: %.3f s in %u "
      "dispatch(es), wall %.2f s; %llu visibility rays; %s.exr %s.png\n",
      r.name.c_str(), r.path.c_str(), r.n, ro.width, ro.height, rotation.c_str(), scene.triangle_count(),
      renderer.bvh().nodes.size(), describe(r.result.features).c_str(), scene.camera ? "from file" : "framed",
      device.c_str(), r.result.device_seconds, r.result.dispatches, wall,
      static_cast<unsigned long long>(r.result.visibility_rays), q.prefix.c_str(), q.prefix.c_str());
}

int render_main(int argc, char** argv) {
  std::set<std::string> options = kOptions, flags = kFlags;
  add_device_options(options, flags);
  Args args(argc, argv, options, flags);
  if (answered_help_or_devices(args, help().c_str())) return 0;
  if (args.has("list-tables")) {
    list_tables();
    return 0;
  }
  RenderRequest q = parse_request(args);
  const GltfLoadOptions limits = parse_limits(args);

  auto t0 = Clock::now();
  Scene scene = load_gltf(args.get("scene", ""), limits);  // input errors come before the device opens
  Image env = read_exr(args.get("env", ""), limits.max_pixels);
  if (std::string bad = environment_problem(env); !bad.empty())
    throw std::runtime_error(args.get("env", "") + ": " + bad);
  DeviceSession session = open_device(args);
  Renderer renderer(*session.device, scene, env);
  if (args.has("full-pipeline")) q.options.features = full_features(renderer.bvh());
  const Rendered r = q.table ? render_table(renderer, q) : render_reference(renderer, env, q);
  write_output_pair(q.prefix, encode_exr(r.result.image), encode_png(r.result.image, q.exposure));
  print_summary(r, q, scene, renderer, session.device->name(),
                std::chrono::duration<double>(Clock::now() - t0).count());
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return sbn::run_tool("sbn-render", render_main, argc, argv); }
