// sbn-pipeline-cost: what the Vulkan driver spends turning a shader that reads a baked table
// into machine code, through the GLSL const-array path and through the storage-buffer path,
// per N (docs/library.md, "The const-array cut-off"): vkCreateComputePipelines, and the first
// dispatch (lavapipe compiles the shader with LLVM there, not at pipeline creation). The
// shader cache is off (MESA_SHADER_CACHE_DISABLE), so every pipeline is compiled anew.
//   sbn-pipeline-cost [--sizes 8,16,32,64,128] [--reps 3]
// Prints one line per (N, path): median process CPU seconds of each step and wall seconds.
#include <sys/resource.h>

#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "cli/args.h"
#include "device/buffer.h"
#include "device/commands.h"
#include "device/compute_pipeline.h"
#include "device/device.h"
#include "device/instance.h"
#include "tables/table_header.h"

namespace {

double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);  // every thread: the driver may compile on its own threads
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

sbn::Table fibonacci_table(uint32_t n) {
  sbn::Table t;
  t.n = n;
  t.qs = 1;
  t.law = "inverse-square";
  const double golden = (1.0 + std::sqrt(5.0)) / 2.0;
  for (uint32_t i = 0; i < n; ++i) {
    double z = 1.0 - (2.0 * i + 1.0) / n, r = std::sqrt(1.0 - z * z), phi = 2.0 * std::numbers::pi * i / golden;
    t.xyz.insert(t.xyz.end(), {float(r * std::cos(phi)), float(r * std::sin(phi)), float(z)});
  }
  return t;
}

// The consumer's use: point i % N for every invocation (a dynamic index).
std::vector<uint32_t> compile(const std::filesystem::path& dir, uint32_t n, bool buffer) {
  const std::string name = sbn::table_name("sbn", n);
  std::string M = name;
  for (char& c : M) c = char(std::toupper(static_cast<unsigned char>(c)));
  std::ofstream(dir / (name + ".h")) << sbn::format_table_header(
      fibonacci_table(n), {"sbn-pipeline-cost", "fibonacci", "sbn-pipeline-cost"});
  std::ofstream(dir / "t.comp") << "#version 450\n#extension GL_GOOGLE_include_directive : require\n"
                                << (buffer ? "#define SBN_CONST_ARRAY_MAX_N 0\n"
                                           : "#define SBN_CONST_ARRAY_MAX_N 1048576\n")
                                << "#include \"" << name << ".h\"\nlayout(local_size_x = 64) in;\n"
                                << "layout(std430, binding = 0) writeonly buffer Out { float o[]; };\n"
                                << (buffer ? "layout(std430, binding = 1) " + M + "_BUFFER;\n" : "")
                                << "void main() { uint i = gl_GlobalInvocationID.x;\n  vec3 p = " << M << "_POINT(i % "
                                << M << "_N);\n  o[i] = p.x + p.y + p.z; }\n";
  std::string cmd = std::string(SBN_GLSLANG) + " -V --target-env vulkan1.2 --quiet -o " + (dir / "t.spv").string() +
                    " " + (dir / "t.comp").string();
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("glslangValidator failed: " + cmd);
  std::ifstream in(dir / "t.spv", std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<uint32_t> words(bytes.size() / 4);
  std::memcpy(words.data(), bytes.data(), words.size() * 4);
  return words;
}

int run(int argc, char** argv) {
  sbn::Args args(argc, argv, {"sizes", "reps"}, {"help"});
  if (args.has("help")) {
    std::printf("usage: sbn-pipeline-cost [--sizes 8,16,32,64,128] [--reps 3]\n");
    return 0;
  }
  std::vector<uint32_t> sizes;
  for (const std::string& s : sbn::split_list(args.get("sizes", "8,16,32,64,128")))
    sizes.push_back(uint32_t(std::stoul(s)));
  const int reps = int(args.integer("reps", 3, 1, 100));
  setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);
  sbn::Instance instance(false);
  sbn::Device device(instance);
  const auto dir = std::filesystem::temp_directory_path() / ("sbn-pipeline-cost-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  std::printf("device: %s; median of %d, shader cache off\n", device.name().c_str(), reps);
  for (uint32_t n : sizes) {
    for (bool buffer : {false, true}) {
      std::vector<uint32_t> spirv = compile(dir, n, buffer);
      std::vector<double> create, first, total, wall;
      const uint32_t groups = (n + 63) / 64;
      sbn::Buffer out(device, groups * 64 * sizeof(float)), table(device, n * 3 * sizeof(float));
      for (int r = 0; r < reps; ++r) {
        double c0 = cpu_seconds();
        auto w0 = std::chrono::steady_clock::now();
        sbn::ComputePipeline pipeline(device, spirv.data(), spirv.size() * 4, buffer ? 2 : 1, 0, {});
        double c1 = cpu_seconds();
        if (buffer)
          pipeline.bind({{0, &out}, {1, &table}});
        else
          pipeline.bind({{0, &out}});
        sbn::Commands cmd(device);
        cmd.begin();
        cmd.dispatch(pipeline, groups, nullptr);
        cmd.submit_and_wait();
        double c2 = cpu_seconds();
        wall.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count());
        create.push_back(c1 - c0);
        first.push_back(c2 - c1);
        total.push_back(c2 - c0);
      }
      auto median = [](std::vector<double> v) {
        std::sort(v.begin(), v.end());
        return v[v.size() / 2];
      };
      std::printf("N = %5u  %-14s  CPU s: create %7.3f, first dispatch %8.3f, total %8.3f; wall %8.3f s\n", n,
                  buffer ? "storage buffer" : "const array", median(create), median(first), median(total),
                  median(wall));
      std::fflush(stdout);
    }
  }
  std::filesystem::remove_all(dir);
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return sbn::run_cli("sbn-pipeline-cost", run, argc, argv); }
