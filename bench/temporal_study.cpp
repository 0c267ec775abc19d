// sbn-temporal-study: temporal accumulation with a direction sequence. A renderer that takes
// K directions a frame and averages the frames sees, at frame t, the aligned block
// [tK, (t+1)K) of its sequence, and after T frames the mean of T such images. For each
// environment map and each sequence file (4096 points, one per line; any order) it renders
// the frames t = 0 .. T-1 through the storage-buffer path of the progressive table's shader
// (the points are uploaded as the table) and appends one CSV row per frame: the RMSE of the
// frame and of the running mean against the environment-quadrature reference.
// bench/temporal_study.sh makes the sequences and the report (docs/progressive.md).
#include <chrono>
#include <cstdio>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "cli/args.h"
#include "cli/device_options.h"
#include "render/gltf.h"
#include "render/reference.h"
#include "render/renderer.h"
#include "render/ssim.h"
#include "render/variants.h"
#include "sets/point_file.h"
#include "study_inputs.h"

namespace {

const char* kHelp =
    "usage: sbn-temporal-study --scene S --env A.exr,B.exr,... --sequence NAME=FILE,... --out rows.csv [options]\n"
    "\n"
    "  --sizes 16,32        directions per frame K (powers of two)\n"
    "  --frames T           frames per sequence (default 64; T K <= the sequence's points)\n"
    "  --width W --height H default 64 x 64\n"
    "  --reference-directions D  default 16384\n"
    "Appends rows scene,env,sequence,k,frame,frame_rmse,mean_rmse (frame from 1; mean: of\n"
    "frames 1..frame) to the CSV, with a header if the file is new. A sequence name may repeat\n"
    "(one row set per file: say NAME=FILE1,NAME=FILE2 for repetitions); the repetition index is\n"
    "the file's position among those with its name.\n";

struct Sequence {
  std::string name;
  uint32_t repetition;
  std::vector<float> xyz;
};

// --sequence NAME=FILE,...: each file holds n points (the shader's table size); a name given
// again is a further repetition of that sequence.
std::vector<Sequence> read_sequences(const std::string& list, uint32_t n) {
  std::vector<Sequence> sequences;
  for (const std::string& item : sbn::split_list(list)) {
    auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0) throw sbn::UsageError("--sequence: NAME=FILE, not '" + item + "'");
    sbn::Points p = sbn::read_point_file(item.substr(eq + 1));
    if (p.size() != n)
      throw sbn::UsageError(item.substr(eq + 1) + ": " + std::to_string(p.size()) + " points, the shader takes " +
                            std::to_string(n));
    Sequence s{item.substr(0, eq), 1, {}};
    for (const auto& q : sequences)
      if (q.name == s.name) ++s.repetition;
    for (const auto& x : p) s.xyz.insert(s.xyz.end(), {float(x.x), float(x.y), float(x.z)});
    sequences.push_back(std::move(s));
  }
  return sequences;
}

// Frames 1..frames of k points each, accumulated; one row per frame.
void accumulate_frames(sbn::render::Renderer& renderer, const sbn::render::TableVariant& v,
                       const sbn::render::RenderOptions& base, const sbn::render::Image& reference, uint32_t k,
                       uint32_t frames, const std::string& prefix, std::ofstream& out) {
  using namespace sbn::render;
  Image mean = reference;
  std::fill(mean.data.begin(), mean.data.end(), 0.0f);
  std::vector<double> sum(mean.data.size(), 0.0);
  for (uint32_t t = 0; t < frames; ++t) {
    RenderOptions o = base;
    o.sample_count = k;
    o.first_sample = t * k;
    Image frame = renderer.render(v, o).image;
    for (size_t i = 0; i < sum.size(); ++i) {
      sum[i] += frame.data[i];
      mean.data[i] = float(sum[i] / double(t + 1));
    }
    char line[256];
    std::snprintf(line, sizeof line, "%s,%u,%u,%.6g,%.6g\n", prefix.c_str(), k, t + 1, rmse(frame, reference),
                  rmse(mean, reference));
    out << line;
  }
  out.flush();
}

int study(int argc, char** argv) {
  using namespace sbn;
  using namespace sbn::render;
  std::set<std::string> options = {
      "scene", "env", "sequence", "out", "sizes", "frames", "width", "height", "reference-directions"};
  std::set<std::string> flags = {"help"};
  add_device_options(options, flags);
  Args args(argc, argv, options, flags);
  if (answered_help_or_devices(args, kHelp)) return 0;
  for (const char* required : {"scene", "env", "sequence", "out"})
    if (!args.has(required)) throw UsageError(std::string("--") + required + " is required (see --help)");
  const std::vector<uint32_t> sizes = args.integer_list("sizes", "16,32", 1, 4096);
  for (uint32_t k : sizes)
    if ((k & (k - 1)) != 0) throw UsageError("--sizes: " + std::to_string(k) + " is not a power of two");
  const uint32_t frames = uint32_t(args.integer("frames", 64, 1, 4096));
  // The shader: the progressive table's, whose table is read from a storage buffer of n points.
  const TableVariant* shader = nullptr;
  for (const TableVariant& v : table_variants())
    if (v.progressive && v.in_buffer) shader = &v;
  if (!shader) throw UsageError("this build has no progressive table on the storage-buffer path");
  const std::vector<Sequence> sequences = read_sequences(args.get("sequence", ""), shader->n);
  for (uint32_t k : sizes)
    if (uint64_t(k) * frames > shader->n)
      throw UsageError(std::to_string(frames) + " frames of " + std::to_string(k) + " need more than " +
                       std::to_string(shader->n) + " points");
  RenderOptions base;
  base.width = uint32_t(args.integer("width", 64, 16, 4096));
  base.height = uint32_t(args.integer("height", 64, 16, 4096));
  QuadratureParams qp;
  qp.directions = uint32_t(args.integer("reference-directions", 16384, 1, 1u << 22));
  bench::StudyInputs in = bench::load_study_inputs(args);
  std::ofstream out =
      bench::open_rows(args.get("out", ""), "scene,env,sequence,repetition,k,frame,frame_rmse,mean_rmse");
  DeviceSession session = open_device(args);
  Renderer renderer(*session.device, in.scene, in.envs.front().second);
  for (const auto& [env_name, env] : in.envs) {
    renderer.set_environment(env);
    const Image reference = renderer.render(environment_quadrature(env, qp), base).image;
    auto t0 = std::chrono::steady_clock::now();
    for (const Sequence& s : sequences) {
      TableVariant v = *shader;
      v.xyz = s.xyz.data();
      const std::string prefix = in.scene_name + "," + env_name + "," + s.name + "," + std::to_string(s.repetition);
      for (uint32_t k : sizes) accumulate_frames(renderer, v, base, reference, k, frames, prefix, out);
    }
    std::fprintf(stderr, "sbn-temporal-study: %s / %s: %.1f s\n", in.scene_name.c_str(), env_name.c_str(),
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return sbn::run_tool("sbn-temporal-study", study, argc, argv); }
