// sbn-speed: times one simulation iteration (move + all-pairs acceleration + velocity update)
// on a Vulkan device through GpuSimulation, and the same float32 arithmetic as native C++
// (bench/native_kernel.cpp, checked to the bit first: native_agreement.h), interleaved so
// that machine noise hits both. See docs/speed.md.
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli/args.h"
#include "cli/device_options.h"
#include "interference.h"
#include "native_agreement.h"
#include "native_kernel.h"
#include "sets/basic_sets.h"
#include "simulation/cpu_twin.h"
#include "simulation/gpu_simulation.h"
#include "util/atomic_file.h"

namespace {

using namespace sbn;
using namespace sbn::bench;
using Clock = std::chrono::steady_clock;

// The laws the time tables cover: kLaws' rows marked `timed`.
std::vector<Law> timed_laws() {
  std::vector<Law> out;
  for (const LawInfo& l : kLaws)
    if (l.timed) out.push_back(l.law);
  return out;
}

std::string timed_law_names() {
  std::string out;
  std::vector<Law> laws = timed_laws();
  for (size_t k = 0; k < laws.size(); ++k)
    out += (k == 0 ? "" : k + 1 == laws.size() ? " and " : ", ") + std::string(law_name(laws[k]));
  return out;
}

const std::string kHelp =
    "usage: sbn-speed [options]\n"
    "\n"
    "Times one simulation iteration (move + all-pairs acceleration + velocity update) on the\n"
    "Vulkan device (GpuSimulation, timestamp queries) and in a native C++ loop of the same\n"
    "float32 arithmetic (SoA, omp simd over targets, OpenMP over all cores), for the\n" +
    timed_law_names() +
    " laws, then the cost curve of the default law over N. First\n"
    "checks the native loop against the device bit for bit, on starts that reach every\n"
    "branch of the shaders; exits 1 if any float differs.\n"
    "\n"
    "  --sizes LIST         N of the main table (default 1024,4096,16384)\n"
    "  --curve LIST         N of the cost curve (default 256,512,1024,2048,4096,8192,16384;\n"
    "                       'none' skips it)\n"
    "  --reps R             repetitions per measurement, median reported (default 5)\n"
    "  --target-ms T        wall time each repetition aims at per side (default 200)\n"
    "  --retries K          repeat a repetition up to K times while other processes use the\n"
    "                       CPU (more than 2 ticks + 5%, from /proc/stat; default 4, at\n"
    "                       most 60 s of repeated repetitions in all)\n"
    "  --native-variants    also time the native loop built with -mprefer-vector-width=512\n"
    "                       and with -mno-avx512f (AVX2: 16 vector registers, no masks)\n"
    "  --out FILE           also write the results as markdown\n"
    "  --verbose            print every repetition's times to stderr\n";

struct Side {
  std::vector<double> ms;  // per repetition, ms per iteration
  double median() const {
    std::vector<double> v = ms;
    std::sort(v.begin(), v.end());
    size_t m = v.size() / 2;
    return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
  }
  double min() const { return *std::min_element(ms.begin(), ms.end()); }
};

struct Row {
  uint32_t n;
  Law law;
  uint32_t gpu_iters, native_iters;
  Side gpu, gpu_wall, native;
  std::vector<Side> variants;  // kNativeWidth512, kNativeAvx2 when asked
};

std::vector<uint32_t> parse_sizes(const Args& args, const char* option, const char* fallback) {
  if (args.get(option, fallback) == "none") return {};
  return args.integer_list(option, fallback, 2, 1u << 20);
}

SimParams params_for(Law law) {
  SimParams p;
  p.law = law;
  p.tolerance = 0.0;  // never stops early: every iteration does the full work
  return p;
}

void native_setup(NativeState& s, const NativeKernel& k, const Points& start, Law law, double qs, double antipode) {
  native_init(s, k, to_float_xyz(start), params_for(law), qs, antipode);
}

double time_native(NativeState& s, const NativeKernel& k, uint32_t iters) {
  auto t0 = Clock::now();
  for (uint32_t i = 0; i < iters; ++i) k.iterate(s);
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

uint32_t iterations_for(double seconds_per_iteration, double target_s) {
  double k = std::ceil(target_s / std::max(seconds_per_iteration, 1e-9));
  return uint32_t(std::clamp(k, 1.0, 1e6));
}

QuietStats g_quiet;
int g_max_retries = 4;
bool g_verbose = false;

// One (N, law) measurement: construct, warm up (lavapipe compiles shaders at the first
// dispatch), size the repetitions, then alternate Vulkan and native repetitions.
Row measure(const Device& device, uint32_t n, Law law, int reps, double target_s, bool variants, bool with_native) {
  Row row{n, law, 0, 0, {}, {}, {}, {}};
  Points start = random_points(n, 1);
  GpuSimulation gpu(device, params_for(law), start);
  const Points gpu_start = gpu.positions();  // native starts from the device's float32 positions
  gpu.run(2);                                // warm-up
  // The faster of two single iterations sizes the repetitions (one can be disturbed).
  double g1 = std::min(gpu.run(1).device_seconds, gpu.run(1).device_seconds);
  row.gpu_iters = iterations_for(g1, target_s);

  std::vector<const NativeKernel*> kernels;
  if (with_native) kernels.push_back(&kNativeMarchNative);
  if (with_native && variants) {
    kernels.push_back(&kNativeWidth512);
    kernels.push_back(&kNativeAvx2);
  }
  std::vector<NativeState> states(kernels.size());
  std::vector<uint32_t> native_iters(kernels.size());
  for (size_t v = 0; v < kernels.size(); ++v) {
    native_setup(states[v], *kernels[v], gpu_start, law, gpu.qs(), gpu.antipode());
    time_native(states[v], *kernels[v], 1);  // warm-up (threads, pages)
    double c1 = std::min(time_native(states[v], *kernels[v], 1), time_native(states[v], *kernels[v], 1));
    native_iters[v] = iterations_for(c1, target_s);
  }
  row.native_iters = kernels.empty() ? 0 : native_iters[0];
  row.variants.resize(kernels.empty() ? 0 : kernels.size() - 1);

  auto run_gpu = [&] {
    double wall_ms = 0.0;
    double ms = quiet_run(
        [&] {
          auto t0 = Clock::now();
          RunResult r = gpu.run(row.gpu_iters);
          wall_ms = 1e3 * std::chrono::duration<double>(Clock::now() - t0).count() / r.iterations;
          return 1e3 * r.device_seconds / r.iterations;
        },
        g_quiet, g_max_retries);
    row.gpu.ms.push_back(ms);
    row.gpu_wall.ms.push_back(wall_ms);
  };
  auto run_native = [&] {
    for (size_t v = 0; v < kernels.size(); ++v) {
      double ms =
          quiet_run([&] { return 1e3 * time_native(states[v], *kernels[v], native_iters[v]) / native_iters[v]; },
                    g_quiet, g_max_retries);
      (v == 0 ? row.native : row.variants[v - 1]).ms.push_back(ms);
    }
  };
  for (int r = 0; r < reps; ++r) {
    if (r % 2 == 0) {
      run_gpu();
      run_native();
    } else {
      run_native();
      run_gpu();
    }
  }
  if (g_verbose) {
    std::fprintf(stderr, "N=%u %s: Vulkan ms", n, std::string(law_name(law)).c_str());
    for (double v : row.gpu.ms) std::fprintf(stderr, " %.3f", v);
    std::fprintf(stderr, "; native ms");
    for (double v : row.native.ms) std::fprintf(stderr, " %.3f", v);
    std::fprintf(stderr, "\n");
  }
  return row;
}

struct TwinCheck {
  Law law;
  double native_vs_twin, vulkan_vs_twin, native_vs_vulkan;
};

double rel_diff(const std::vector<glm::dvec3>& a, const std::vector<glm::dvec3>& ref) {
  double worst = 0.0, scale = 0.0;
  for (size_t i = 0; i < a.size(); ++i) {
    worst = std::max(worst, glm::length(a[i] - ref[i]));
    scale = std::max(scale, glm::length(ref[i]));
  }
  return worst / scale;
}

// The native loop against the double-precision twin (and the Vulkan path) on the same
// float32 positions: a_i at the start, max |a - a_ref| / max |a_ref|.
TwinCheck twin_check(const Device& device, uint32_t n, Law law) {
  GpuSimulation gpu(device, params_for(law), random_points(n, 1));
  Points f = gpu.positions();  // the float32 positions the device holds
  NativeState s;
  native_init(s, kNativeMarchNative, to_float_xyz(f), params_for(law), gpu.qs(), gpu.antipode());
  std::vector<glm::dvec3> native(n);
  for (uint32_t i = 0; i < n; ++i) native[i] = glm::dvec3(s.ax[i], s.ay[i], s.az[i]);
  std::vector<glm::dvec3> twin = cpu_accelerations(f, law, gpu.qs(), acceleration_cap(params_for(law)), gpu.antipode());
  std::vector<glm::dvec3> vulkan = gpu.accelerations();
  return {law, rel_diff(native, twin), rel_diff(vulkan, twin), rel_diff(native, vulkan)};
}

// Least-squares slope of log t over log N.
double fit_exponent(const std::vector<std::pair<double, double>>& nt) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0, k = double(nt.size());
  for (auto [n, t] : nt) {
    double x = std::log(n), y = std::log(t);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  return (k * sxy - sx * sy) / (k * sxx - sx * sx);
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) {
      auto c = line.find(':');
      return c == std::string::npos ? line : line.substr(c + 2);
    }
  return "unknown CPU";
}

// Other processes share the cores: the load average says how much (/proc/loadavg).
std::string load_average() {
  std::ifstream in("/proc/loadavg");
  double a = 0, b = 0, c = 0;
  if (!(in >> a >> b >> c)) return "unknown";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f %.2f %.2f", a, b, c);
  return buf;
}

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

std::string gpairs(uint32_t n, double ms) { return fmt("%.3g", double(n) * n / (ms * 1e-3) / 1e9); }

// The markdown report, printed as it grows and kept for --out.
struct Report {
  std::string md;
  void emit(const std::string& s) {
    std::fputs(s.c_str(), stdout);
    std::fflush(stdout);
    md += s;
  }
};

const char* vulkan_name(const Device& device) { return device.is_lavapipe() ? "lavapipe" : "Vulkan"; }

void emit_header(Report& rep, const Device& device, const std::string& command, int reps) {
  char date[64];
  std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  const char* lp_threads = std::getenv("LP_NUM_THREADS");
  const char* lp_width = std::getenv("LP_NATIVE_VECTOR_WIDTH");
  rep.emit("# sbn-speed\n\n");
  rep.emit("- command: `" + command + "`\n");
  rep.emit(std::string("- date: ") + date + "\n");
  rep.emit("- Vulkan device: " + device.name() + (lp_threads ? std::string(", LP_NUM_THREADS=") + lp_threads : "") +
           (lp_width ? std::string(", LP_NATIVE_VECTOR_WIDTH=") + lp_width : "") + "\n");
  rep.emit("- CPU: " + cpu_model() + ", " + std::to_string(omp_get_num_procs()) + " logical cores; native: " +
           std::to_string(omp_get_max_threads()) + " OpenMP threads, " + kNativeMarchNative.flags + "\n");
  {
    GpuSimulation probe(device, params_for(Law::InverseSquare), random_points(4096, 1));
    rep.emit("- all-pairs shader: " + std::to_string(probe.targets_per_invocation()) + " targets per invocation, " +
             std::to_string(probe.accel_local_size()) + " invocations per workgroup at N = 4096\n");
  }
  rep.emit("- load average at the start (1/5/15 min): " + load_average() + "\n");
  rep.emit("- one iteration = move + all-pairs acceleration + velocity update; " + std::string(vulkan_name(device)) +
           " time from timestamp queries, native from the wall clock; median of " + std::to_string(reps) +
           " repetitions, the two sides alternating, each repetition repeated (up to " + std::to_string(g_max_retries) +
           " times) while another process used the CPU; pairs/s counts N^2 pair evaluations\n\n");
}

struct KernelAgreement {
  bool bits = true;  // native and device agree to the bit on every device start
  bool raw = true;   // kernel and scalar transcription agree on the raw starts
};

KernelAgreement emit_agreement(Report& rep, const Device& device, const NativeKernel& k) {
  KernelAgreement a;
  rep.emit(std::string("## Same arithmetic, bit for bit: ") + k.name + " against " + vulkan_name(device) + "\n\n");
  rep.emit(
      "Initial accelerations, then positions and accelerations after the iterations; each start goes "
      "through GpuSimulation (prepare_start) and the native loop gets the device's float32 positions. "
      "Branch counts: pairs i != j with |c|^2 = 0 / 0 < |c|^2 <= MIN_S2 / the antipode rounding acting; "
      "targets with a zero sum / |a| at the cap; first moves clamped to D / of length 0; first "
      "velocities clamped to D/dt.\n\n");
  rep.emit(
      "| start | law | N | it | pairs 0 | pairs tiny | pairs rounded | sum 0 | capped | move clamped | move 0 "
      "| velocity clamped | floats | differing (max ulps) | scalar ref: floats | differing |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const AgreementRow& r : check_agreement(device, k)) {
    a.bits = a.bits && r.native.differing == 0 && r.scalar.differing == 0;
    const BranchCensus& b = r.census;
    char line[512];
    std::snprintf(
        line, sizeof line,
        "| %s | %s | %u | %u | %llu | %llu | %llu | %u | %u | %u | %u | %u | %llu | %llu (%u) | %llu | %llu |\n",
        r.name.c_str(), std::string(law_name(Law(r.law))).c_str(), r.n, r.iterations, (unsigned long long)b.zero_pairs,
        (unsigned long long)b.tiny_pairs, (unsigned long long)b.rounded_pairs, b.zero_totals, b.capped, b.moves_clamped,
        b.moves_zero, b.velocities_clamped, (unsigned long long)r.native.floats, (unsigned long long)r.native.differing,
        r.native.max_ulps, (unsigned long long)r.scalar.floats, (unsigned long long)r.scalar.differing);
    rep.emit(line);
  }
  rep.emit(
      "\nStarts the device path never gets (prepare_start would jitter them): duplicates, pairs "
      "1e-7..5e-7 rad apart; the kernel's initial accelerations against the scalar transcription.\n\n"
      "| start | law | N | floats | differing (max ulps) |\n|---|---|---|---|---|\n");
  for (const ScalarRow& r : check_raw_starts(k)) {
    a.raw = a.raw && r.scalar.differing == 0;  // CPU against CPU: required everywhere
    char line[256];
    std::snprintf(line, sizeof line, "| %s | %s | %u | %llu | %llu (%u) |\n", r.name.c_str(),
                  std::string(law_name(Law(r.law))).c_str(), r.n, (unsigned long long)r.scalar.floats,
                  (unsigned long long)r.scalar.differing, r.scalar.max_ulps);
    rep.emit(line);
  }
  rep.emit("\n");
  return a;
}

// Same arithmetic? Bit for bit against the device, then against the twin at N = 1024.
// Returns whether the checks this device requires passed.
bool emit_checks(Report& rep, const Device& device, bool variants) {
  const char* vname = vulkan_name(device);
  std::vector<const NativeKernel*> checked = {&kNativeMarchNative};
  if (variants) checked.insert(checked.end(), {&kNativeWidth512, &kNativeAvx2});
  // Bit identity is required where the driver's arithmetic is known (lavapipe: IEEE sqrt and
  // division, no fusing). Another device's compiler may fuse or approximate, so there the
  // tables only report the differences and the twin check below decides.
  const bool need_bits = device.is_lavapipe();
  bool bits = true, raw = true;
  for (const NativeKernel* k : checked) {
    KernelAgreement a = emit_agreement(rep, device, *k);
    bits = bits && a.bits;
    raw = raw && a.raw;
  }
  rep.emit(bits ? std::string("native agrees with ") + vname + " to the bit in every case above.\n\n"
                : std::string(need_bits ? "MISMATCH: " : "") + "native differs from " + vname + " (see 'differing')" +
                      (need_bits ? "" : "; not required on this device") + ".\n\n");
  if (!raw) rep.emit("MISMATCH: the native kernel differs from the scalar transcription on the raw starts.\n\n");
  bool agree = raw && (bits || !need_bits);

  rep.emit("## Against the double twin (N = 1024, initial accelerations, max |a - a_ref| / max |a_ref|)\n\n");
  rep.emit(std::string("| law | native vs twin | ") + vname + " vs twin | native vs " + vname +
           " |\n|---|---|---|---|\n");
  for (Law law : timed_laws()) {
    TwinCheck c = twin_check(device, 1024, law);
    agree = agree && c.native_vs_twin < 1e-5;
    rep.emit("| " + std::string(law_name(law)) + " | " + fmt("%.2g", c.native_vs_twin) + " | " +
             fmt("%.2g", c.vulkan_vs_twin) + " | " + fmt("%.2g", c.native_vs_vulkan) + " |\n");
  }
  rep.emit("\n");
  return agree;
}

struct Timing {
  int reps;
  double target_s;
  bool variants;
};

// The main table: every size of --sizes and every timed law.
std::vector<Row> emit_time_table(Report& rep, const Device& device, const std::vector<uint32_t>& sizes,
                                 const Timing& t) {
  const char* vname = vulkan_name(device);
  std::vector<Row> rows;
  rep.emit("## Time per iteration\n\n");
  std::string head = std::string("| N | law | ") + vname + " ms | native ms | " + vname +
                     " G pairs/s | native G pairs/s | " + vname + "/native | same, fastest reps | " + vname +
                     " wall ms |";
  std::string rule = "|---|---|---|---|---|---|---|---|---|";
  if (t.variants) {
    head += " native 512-bit ms | native AVX2 ms | " + std::string(vname) + "/AVX2 |";
    rule += "---|---|---|";
  }
  rep.emit(head + "\n" + rule + "\n");
  for (uint32_t n : sizes)
    for (Law law : timed_laws()) {
      Row r = measure(device, n, law, t.reps, t.target_s, t.variants, true);
      double g = r.gpu.median(), c = r.native.median();
      std::string line = "| " + std::to_string(n) + " | " + std::string(law_name(law)) + " | " + fmt("%.3f", g) +
                         " | " + fmt("%.3f", c) + " | " + gpairs(n, g) + " | " + gpairs(n, c) + " | " +
                         fmt("%.2f", g / c) + " | " + fmt("%.2f", r.gpu.min() / r.native.min()) + " | " +
                         fmt("%.3f", r.gpu_wall.median()) + " |";
      if (t.variants)
        line += std::string(" ") + fmt("%.3f", r.variants[0].median()) + " | " + fmt("%.3f", r.variants[1].median()) +
                " | " + fmt("%.2f", g / r.variants[1].median()) + " |";
      rep.emit(line + "\n");
      rows.push_back(std::move(r));
    }
  rep.emit("\n(" + std::string(vname) + " iterations per repetition: ");
  for (size_t i = 0; i < rows.size(); ++i)
    rep.emit((i ? ", " : "") + std::to_string(rows[i].n) + "/" + std::string(law_name(rows[i].law)) + " " +
             std::to_string(rows[i].gpu_iters));
  rep.emit("; native: ");
  for (size_t i = 0; i < rows.size(); ++i) rep.emit((i ? ", " : "") + std::to_string(rows[i].native_iters));
  rep.emit(")\n\n");
  return rows;
}

// "fitted exponent ...": all sizes, and from N = 2048 on where that leaves out some.
void emit_exponents(Report& rep, const char* vname, const std::vector<std::pair<double, double>>& g,
                    const std::vector<std::pair<double, double>>& c) {
  rep.emit("\nfitted exponent of N (least squares on log t = a + b log N), all sizes: " + std::string(vname) + " " +
           fmt("%.2f", fit_exponent(g)) + ", native " + fmt("%.2f", fit_exponent(c)));
  std::vector<std::pair<double, double>> g2, c2;
  for (size_t i = 0; i < g.size(); ++i)
    if (g[i].first >= 2048) {
      g2.push_back(g[i]);
      c2.push_back(c[i]);
    }
  if (g2.size() >= 2 && g2.size() < g.size())
    rep.emit("; N >= 2048: " + std::string(vname) + " " + fmt("%.2f", fit_exponent(g2)) + ", native " +
             fmt("%.2f", fit_exponent(c2)));
  rep.emit("\n");
}

// Cost curve, default law; rows measured for the main table are reused.
void emit_cost_curve(Report& rep, const Device& device, const std::vector<uint32_t>& curve,
                     const std::vector<Row>& rows, const Timing& t) {
  const char* vname = vulkan_name(device);
  rep.emit("## Cost curve (inverse-square)\n\n| N | " + std::string(vname) + " ms | native ms | " + vname +
           "/native |\n|---|---|---|---|\n");
  std::vector<std::pair<double, double>> g, c;
  for (uint32_t n : curve) {
    const Row* found = nullptr;
    for (const Row& r : rows)
      if (r.n == n && r.law == Law::InverseSquare) found = &r;
    Row fresh;
    if (!found) {
      fresh = measure(device, n, Law::InverseSquare, t.reps, t.target_s, false, true);
      found = &fresh;
    }
    double gm = found->gpu.median(), cm = found->native.median();
    g.push_back({double(n), gm});
    c.push_back({double(n), cm});
    rep.emit("| " + std::to_string(n) + " | " + fmt("%.3f", gm) + " | " + fmt("%.3f", cm) + " | " +
             fmt("%.2f", gm / cm) + " |\n");
  }
  if (g.size() >= 2) emit_exponents(rep, vname, g, c);
}

int speed(int argc, char** argv) {
  std::set<std::string> options = {"sizes", "curve", "reps", "target-ms", "retries", "out"};
  std::set<std::string> flags = {"help", "native-variants", "verbose"};
  add_device_options(options, flags);
  Args args(argc, argv, options, flags);
  if (answered_help_or_devices(args, kHelp.c_str())) return 0;
  std::vector<uint32_t> sizes = parse_sizes(args, "sizes", "1024,4096,16384");
  std::vector<uint32_t> curve = parse_sizes(args, "curve", "256,512,1024,2048,4096,8192,16384");
  Timing timing{int(args.integer("reps", 5, 1, 1000)), args.number("target-ms", 200, 1, 1e6) * 1e-3,
                args.has("native-variants")};
  g_max_retries = int(args.integer("retries", 4, 0, 1000));
  g_verbose = args.has("verbose");
  std::string out = args.get("out", "");

  DeviceSession session = open_device(args);
  const Device& device = *session.device;
  std::string command = "sbn-speed";
  for (int i = 1; i < argc; ++i) command += std::string(" ") + argv[i];
  Report rep;
  emit_header(rep, device, command, timing.reps);
  const bool agree = emit_checks(rep, device, timing.variants);
  std::vector<Row> rows = emit_time_table(rep, device, sizes, timing);
  if (!curve.empty()) emit_cost_curve(rep, device, curve, rows, timing);
  rep.emit("\nload average at the end (1/5/15 min): " + load_average() + "; repetitions kept " +
           std::to_string(g_quiet.measured) + ", repeated because another process used the CPU " +
           std::to_string(g_quiet.retried) + ", kept although disturbed " + std::to_string(g_quiet.noisy) + "\n");
  if (!out.empty()) write_file_atomically(out, rep.md);
  return agree ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) { return sbn::run_tool("sbn-speed", speed, argc, argv); }
