// sbn-speed-proto: measures prototype variants of the all-pairs shader (bench/proto/, never
// used by the project) against the project's GpuSimulation and the native loop, to find
// which shader changes would close the gap (docs/speed.md). Each variant runs the same
// iteration as GpuSimulation (move, barrier, accelerate + velocity update, barrier; batches
// of 64, timestamp queries) and is checked against the double-precision twin.
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "bench_proto_spv.h"
#include "cli/args.h"
#include "cli/device_options.h"
#include "device/buffer.h"
#include "device/commands.h"
#include "device/compute_pipeline.h"
#include "device/timestamps.h"
#include "interference.h"
#include "native_kernel.h"
#include "sets/basic_sets.h"
#include "simulation/cpu_twin.h"
#include "simulation/gpu_simulation.h"

namespace {

using namespace sbn;
using namespace sbn::bench;
using Clock = std::chrono::steady_clock;

const char* kHelp =
    "usage: sbn-speed-proto [options]\n"
    "\n"
    "Times prototype variants of the all-pairs shader (bench/proto/accel_proto.comp) against\n"
    "the project's GpuSimulation and the native loop; checks each against the twin.\n"
    "\n"
    "  --sizes LIST         N (default 4096)\n"
    "  --laws LIST          inverse-square,cosine (default both)\n"
    "  --variants LIST      names to run (default all; see the table)\n"
    "  --reps R             repetitions, median reported (default 5)\n"
    "  --target-ms T        wall time each repetition aims at per variant (default 200)\n"
    "  --retries K          repeat a repetition up to K times while other processes use the CPU\n";

struct Spv {
  const uint32_t* code;
  size_t bytes;
};

struct Variant {
  std::string name;
  Spv spv;
  uint32_t targets;
  const char* what;
};

std::vector<Variant> all_variants() {
#define SPV(x) Spv{x, sizeof(x)}
  return {
      {"base-t8", SPV(proto_base_spv), 8, "snapshot of shaders/accel.comp at 8 targets, with the push layout of bench/proto (check of this runner)"},
      {"loop-t4", SPV(proto_v0_spv), 4, "accel.comp's loop, 4 targets per invocation"},
      {"loop-t8", SPV(proto_v0_spv), 8, "accel.comp's loop, 8 targets"},
      {"loop-t16", SPV(proto_v0_spv), 16, "accel.comp's loop, 16 targets"},
      {"shared-t8", SPV(proto_v1_spv), 8, "x_j staged in a shared-memory tile, 8 targets"},
      {"bcast-t4", SPV(proto_v2_spv), 4, "x_j: one load per lane + subgroupBroadcast, 4 targets"},
      {"bcast-t8", SPV(proto_v2_spv), 8, "x_j: one load per lane + subgroupBroadcast, 8 targets"},
      {"bcast-t16", SPV(proto_v2_spv), 16, "x_j: one load per lane + subgroupBroadcast, 16 targets"},
      {"bcast8u-t4", SPV(proto_v3_spv), 4, "as bcast, broadcast loop unrolled by 8, 4 targets"},
      {"bcast8u-t8", SPV(proto_v3_spv), 8, "as bcast, broadcast loop unrolled by 8, 8 targets"},
      {"bcast8u-t16", SPV(proto_v3_spv), 16, "as bcast, broadcast loop unrolled by 8, 16 targets"},
      {"fmm-t8", SPV(proto_v0f_spv), 8, "accel.comp's loop, min/max as compare+select, 8 targets"},
      {"fmm-t16", SPV(proto_v0f_spv), 16, "accel.comp's loop, min/max as compare+select, 16 targets"},
      {"bcast8u-fmm-t8", SPV(proto_v3f_spv), 8, "bcast8u + min/max as compare+select, 8 targets"},
      {"bcast8u-fmm-t16", SPV(proto_v3f_spv), 16, "bcast8u + min/max as compare+select, 16 targets"},
      {"unroll4-t8", SPV(proto_v5_spv), 8, "j loop unrolled by 4 by hand, 8 targets"},
      {"unroll4-t16", SPV(proto_v5_spv), 16, "j loop unrolled by 4 by hand, 16 targets"},
      {"unroll4-fmm-t16", SPV(proto_v5f_spv), 16, "unroll4 + min/max as compare+select, 16 targets"},
      {"noload-t8", SPV(proto_v4_spv), 8, "cost probe: no x_j load at all (wrong forces), 8 targets"},
      {"noload-t16", SPV(proto_v4_spv), 16, "cost probe: no x_j load at all (wrong forces), 16 targets"},
  };
#undef SPV
}

uint32_t local_size_for(uint32_t items) {  // as GpuSimulation
  uint32_t local = 64;
  while (local > 8 && (items + local - 1) / local < 4) local /= 2;
  return local;
}

uint32_t bits_of(float f) {
  uint32_t u;
  std::memcpy(&u, &f, 4);
  return u;
}

// GpuSimulation's iteration with another accel shader.
class ProtoSim {
 public:
  ProtoSim(const Device& device, const Variant& v, Law law, const std::vector<float>& xyz, double qs)
      : n_(uint32_t(xyz.size() / 3)),
        targets_(v.targets),
        move_local_(local_size_for(n_)),
        accel_local_(local_size_for((n_ + targets_ - 1) / targets_)),
        pos_(device, 16ull * n_),
        vel_(device, 16ull * n_),
        acc_(device, 16ull * n_),
        steps_(device, 4ull * (kBatch + 1)),
        move_(device, proto_move_spv, sizeof(proto_move_spv), 4, sizeof(Push), {move_local_}),
        accel_(device, v.spv.code, v.spv.bytes, 4, sizeof(Push), {accel_local_, uint32_t(law), targets_}),
        cmd_(device),
        ts_(device, 2) {
    SimParams p;
    p.law = law;
    push_ = {n_, 1, 1, float(p.dt), float(p.max_step), float(p.damping), float(qs * qs), 0.0f,
             float(std::min(acceleration_cap(p), 1e30))};
    move_.bind({&pos_, &vel_, &acc_, &steps_});
    accel_.bind({&pos_, &vel_, &acc_, &steps_});
    float* x = pos_.as<float>();
    for (uint32_t i = 0; i < n_; ++i) {
      for (int c = 0; c < 3; ++c) x[4 * i + c] = xyz[3 * i + c];
      x[4 * i + 3] = 0.0f;
    }
    cmd_.begin();
    cmd_.dispatch(accel_, groups(accel_local_, (n_ + targets_ - 1) / targets_), &push_);
    cmd_.submit_and_wait();
  }
  std::vector<glm::dvec3> accelerations() const {
    std::vector<glm::dvec3> out(n_);
    const float* a = acc_.as<float>();
    for (uint32_t i = 0; i < n_; ++i) out[i] = glm::dvec3(a[4 * i], a[4 * i + 1], a[4 * i + 2]);
    return out;
  }
  // Device seconds for `iterations` iterations (tolerance 0: all of them run).
  double run(uint32_t iterations) {
    double seconds = 0.0;
    uint32_t* steps = steps_.as<uint32_t>();
    for (uint32_t done = 0; done < iterations;) {
      uint32_t count = std::min(kBatch, iterations - done);
      steps[0] = bits_of(std::numeric_limits<float>::infinity());
      VkCommandBuffer cb = cmd_.begin();
      ts_.reset(cb);
      cmd_.fill(steps_, 4, 4ull * count, 0);
      cmd_.barrier();
      ts_.write(cb, 0);
      for (uint32_t k = 0; k < count; ++k) {
        Push pc = push_;
        pc.slot = k + 1;
        pc.mode = 0;
        cmd_.dispatch(move_, groups(move_local_, n_), &pc);
        cmd_.barrier();
        cmd_.dispatch(accel_, groups(accel_local_, (n_ + targets_ - 1) / targets_), &pc);
        cmd_.barrier();
      }
      ts_.write(cb, 1);
      cmd_.submit_and_wait();
      seconds += ts_.seconds_between(0, 1);
      done += count;
    }
    return seconds;
  }

 private:
  struct Push {
    uint32_t n, slot, mode;
    float dt, max_step, damping, qs2, tolerance, accel_cap;
  };
  static constexpr uint32_t kBatch = 64;
  static uint32_t groups(uint32_t local, uint32_t items) { return (items + local - 1) / local; }
  uint32_t n_, targets_, move_local_, accel_local_;
  Buffer pos_, vel_, acc_, steps_;
  ComputePipeline move_, accel_;
  Commands cmd_;
  Timestamps ts_;
  Push push_;
};

double minimum(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

double rel_diff(const std::vector<glm::dvec3>& a, const std::vector<glm::dvec3>& ref) {
  double worst = 0.0, scale = 0.0;
  for (size_t i = 0; i < a.size(); ++i) {
    worst = std::max(worst, glm::length(a[i] - ref[i]));
    scale = std::max(scale, glm::length(ref[i]));
  }
  return worst / scale;
}

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

int proto(int argc, char** argv) {
  std::set<std::string> options = {"sizes", "laws", "variants", "reps", "target-ms", "retries"};
  std::set<std::string> flags = {"help"};
  add_device_options(options, flags);
  Args args(argc, argv, options, flags);
  if (args.has("help")) {
    std::printf("%s%s", kHelp, kDeviceHelp);
    for (const Variant& v : all_variants()) std::printf("  %-12s %s\n", v.name.c_str(), v.what);
    return 0;
  }
  if (!args.positional().empty()) throw UsageError("unexpected argument '" + args.positional()[0] + "'");
  std::vector<uint32_t> sizes;
  for (const std::string& s : split(args.get("sizes", "4096"))) {
    char* end = nullptr;
    unsigned long v = std::strtoul(s.c_str(), &end, 10);
    if (*end != '\0' || v < 2 || v > (1u << 20)) throw UsageError("--sizes: bad size '" + s + "'");
    sizes.push_back(uint32_t(v));
  }
  std::vector<Law> laws;
  for (const std::string& s : split(args.get("laws", "inverse-square,cosine"))) laws.push_back(parse_law(s));
  std::vector<Variant> variants;
  std::string wanted = args.get("variants", "");
  for (const Variant& v : all_variants()) {
    auto names = split(wanted);
    if (wanted.empty() || std::find(names.begin(), names.end(), v.name) != names.end()) variants.push_back(v);
  }
  if (variants.empty()) throw UsageError("--variants: no known variant named");
  int reps = int(args.integer("reps", 5, 1, 1000));
  double target_s = args.number("target-ms", 200, 1, 1e6) * 1e-3;
  int retries = int(args.integer("retries", 4, 0, 1000));
  QuietStats quiet;
  int mismatches = 0;

  DeviceSession session = open_device(args);
  const Device& device = *session.device;
  std::printf("device: %s; native: %d OpenMP threads\n\n", device.name().c_str(), omp_get_max_threads());
  std::printf("ms: median and fastest repetition; ratios of medians, and (min) of the fastest repetitions\n\n");
  std::printf("| N | law | variant | ms | min ms | G pairs/s | vs project | (min) | vs native | (min) | vs native AVX2 |"
              " max rel. diff to twin | to native |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (uint32_t n : sizes)
    for (Law law : laws) {
      SimParams p;
      p.law = law;
      p.tolerance = 0.0;
      GpuSimulation project(device, p, random_points(n, 1));
      Points f = project.positions();  // the float32 positions every side starts from
      std::vector<float> xyz(3 * n);
      for (uint32_t i = 0; i < n; ++i)
        for (int c = 0; c < 3; ++c) xyz[3 * i + c] = float(f[i][c]);
      const double qs = project.qs();
      const std::vector<glm::dvec3> project_accel0 = project.accelerations();
      std::vector<glm::dvec3> twin = cpu_accelerations(f, law, qs, acceleration_cap(p));
      double project_diff = rel_diff(project.accelerations(), twin);
      double project_ndiff = 0;  // set below, once the native result exists

      std::vector<glm::dvec3> native_a(n);
      {
        NativeState fresh;
        native_init(fresh, kNativeMarchNative, xyz, p, qs);
        for (uint32_t i = 0; i < n; ++i) native_a[i] = glm::dvec3(fresh.ax[i], fresh.ay[i], fresh.az[i]);
      }
      std::vector<std::unique_ptr<ProtoSim>> sims;
      std::vector<double> diffs, ndiffs;
      for (const Variant& v : variants) {
        sims.push_back(std::make_unique<ProtoSim>(device, v, law, xyz, qs));
        diffs.push_back(rel_diff(sims.back()->accelerations(), twin));
        ndiffs.push_back(rel_diff(sims.back()->accelerations(), native_a));
      }
      const NativeKernel* kernels[2] = {&kNativeMarchNative, &kNativeAvx2};
      NativeState ns[2];
      for (int k = 0; k < 2; ++k)
        native_init(ns[k], *kernels[k], xyz, p, qs);

      // Warm up and size every side.
      auto size_for = [&](double one) { return uint32_t(std::clamp(std::ceil(target_s / std::max(one, 1e-9)), 1.0, 1e6)); };
      project.run(2);
      uint32_t project_iters = size_for(project.run(1).device_seconds);
      std::vector<uint32_t> iters;
      for (auto& s : sims) {
        s->run(2);
        iters.push_back(size_for(s->run(1)));
      }
      uint32_t native_iters[2];
      for (int k = 0; k < 2; ++k) {
        kernels[k]->iterate(ns[k]);
        auto t0 = Clock::now();
        kernels[k]->iterate(ns[k]);
        native_iters[k] = size_for(std::chrono::duration<double>(Clock::now() - t0).count());
      }

      std::vector<double> project_ms, native_ms[2];
      std::vector<std::vector<double>> ms(sims.size());
      for (int r = 0; r < reps; ++r) {
        project_ms.push_back(quiet_run(
            [&] {
              RunResult pr = project.run(project_iters);
              return 1e3 * pr.device_seconds / pr.iterations;
            },
            quiet, retries));
        for (int k = 0; k < 2; ++k)
          native_ms[k].push_back(quiet_run(
              [&] {
                auto t0 = Clock::now();
                for (uint32_t i = 0; i < native_iters[k]; ++i) kernels[k]->iterate(ns[k]);
                return 1e3 * std::chrono::duration<double>(Clock::now() - t0).count() / native_iters[k];
              },
              quiet, retries));
        for (size_t v = 0; v < sims.size(); ++v)
          ms[v].push_back(quiet_run([&] { return 1e3 * sims[v]->run(iters[v]) / iters[v]; }, quiet, retries));
      }
      double pm = median(project_ms), nm = median(native_ms[0]), am = median(native_ms[1]);
      double pmin = minimum(project_ms), nmin = minimum(native_ms[0]);
      auto line = [&](const std::string& name, const std::vector<double>& v, double diff, double ndiff) {
        double m = median(v), mn = minimum(v);
        std::printf("| %u | %s | %s | %.3f | %.3f | %.3g | %.2f | %.2f | %.2f | %.2f | %.2f | %.2g | %.2g |\n", n,
                    std::string(law_name(law)).c_str(), name.c_str(), m, mn, double(n) * n / (m * 1e-3) / 1e9,
                    m / pm, mn / pmin, m / nm, mn / nmin, m / am, diff, ndiff);
      };
      project_ndiff = rel_diff(project_accel0, native_a);
      line("project GpuSimulation", project_ms, project_diff, project_ndiff);
      for (size_t v = 0; v < sims.size(); ++v) {
        line(variants[v].name, ms[v], diffs[v], ndiffs[v]);
        // Candidates must compute the same forces; the cost probes do not.
        if (variants[v].name.rfind("noload", 0) != 0 && !(diffs[v] < 1e-5)) ++mismatches;
      }
      for (int k = 0; k < 2; ++k) {
        NativeState fresh;
        native_init(fresh, *kernels[k], xyz, p, qs);
        std::vector<glm::dvec3> a(n);
        for (uint32_t i = 0; i < n; ++i) a[i] = glm::dvec3(fresh.ax[i], fresh.ay[i], fresh.az[i]);
        line(k == 0 ? "native" : "native AVX2", native_ms[k], rel_diff(a, twin), rel_diff(a, native_a));
      }
      std::fflush(stdout);
    }
  std::printf("\nrepetitions kept %d, repeated because another process used the CPU %d, kept although disturbed %d\n",
              quiet.measured, quiet.retried, quiet.noisy);
  if (mismatches) std::printf("MISMATCH: %d variant(s) differ from the twin by >= 1e-5\n", mismatches);
  return mismatches ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) { return sbn::run_tool("sbn-speed-proto", proto, argc, argv); }
