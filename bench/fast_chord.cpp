// sbn-fast-chord: the near-linear pair sum of eq. 4 (simulation/fast_chord_sum) against the
// exact one (simulation/chord_sum): its error and the time per evaluation (sum and gradient),
// per N and per accuracy setting. One CSV row per (N, setting) on stdout; the measurements
// behind docs/scaling.md.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include "cli/args.h"
#include "sets/basic_sets.h"
#include "sets/point_file.h"
#include "simulation/chord_sum.h"
#include "simulation/fast_chord_sum.h"

namespace {

const char* kHelp =
    "usage: sbn-fast-chord [--sizes N,N,...] [--input FILE] [options]\n"
    "\n"
    "Prints one CSV row per size and setting:\n"
    "n,nodes,theta,leaf,sum_rel_err,e2_rel_err,tangent_rel_err,tangent_err,near_pairs,far_pairs,kernel_evals,\n"
    "build_s,fast_s,exact_s,fast_cpu_s,exact_cpu_s\n"
    "sum_rel_err: |S_fast - S| / S; e2_rel_err: the same error as a share of E^2 = 4/3 - S / N^2;\n"
    "tangent_rel_err: rms tangential error over the exact rms tangential gradient; tangent_err: rms\n"
    "tangential error over rms |g| (the scale of each point's terms; a descent sees only tangents). Times: medians over --reps evaluations, seconds.\n"
    "\n"
    "  --sizes LIST    sizes of seeded random sets (default 1024,4096)\n"
    "  --input FILE    points ('x y z' lines) instead of random sets\n"
    "  --seed S        seed of the random sets (default 1)\n"
    "  --nodes LIST    Chebyshev nodes per cell axis (default 8)\n"
    "  --theta LIST    far-pair opening parameters, per mille (default 900)\n"
    "  --leaf LIST     leaf sizes (default 64)\n"
    "  --reps R        timed evaluations per row (default 3)\n"
    "  --no-exact      skip the exact sum (errors reported as -1)\n";

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// CPU seconds of the whole process: on a shared machine the wall clock also counts the waits.
double cpu_seconds() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

int run(int argc, char** argv) {
  sbn::Args args(argc, argv, {"sizes", "input", "seed", "nodes", "theta", "leaf", "reps"}, {"help", "no-exact"});
  if (args.has("help")) {
    std::fputs(kHelp, stdout);
    return 0;
  }
  std::vector<sbn::Points> sets;
  if (args.has("input")) {
    sets.push_back(sbn::read_point_file(args.get("input", "")));
  } else {
    uint64_t seed = args.integer("seed", 1, 0, UINT64_MAX);
    for (uint32_t n : args.integer_list("sizes", "1024,4096", 16, 1u << 22))
      sets.push_back(sbn::random_points(n, seed));
  }
  const auto nodes = args.integer_list("nodes", "8", 2, 16);
  const auto thetas = args.integer_list("theta", "900", 1, 999);
  const auto leaves = args.integer_list("leaf", "64", 1, 1u << 20);
  const int reps = int(args.integer("reps", 3, 1, 1000));
  const bool exact = !args.has("no-exact");
  std::printf(
      "n,nodes,theta,leaf,sum_rel_err,e2_rel_err,tangent_rel_err,tangent_err,near_pairs,far_pairs,kernel_evals,build_s,"
      "fast_s,exact_s,fast_cpu_s,exact_cpu_s\n");
  for (const auto& pts : sets) {
    const size_t n = pts.size();
    sbn::Soa p(n), ge(n), gf(n);
    for (size_t i = 0; i < n; ++i) {
      glm::dvec3 u = glm::normalize(pts[i]);
      p.x[i] = u.x, p.y[i] = u.y, p.z[i] = u.z;
    }
    double se = -1, exact_s = -1, exact_cpu = -1;
    if (exact) {
      std::vector<double> t, c;
      for (int r = 0; r < reps; ++r) {
        auto t0 = Clock::now();
        double c0 = cpu_seconds();
        se = sbn::chord_sum_and_gradient(p, ge);
        t.push_back(seconds_since(t0));
        c.push_back(cpu_seconds() - c0);
      }
      exact_s = median(t), exact_cpu = median(c);
    }
    for (uint32_t q : nodes)
      for (uint32_t th : thetas)
        for (uint32_t leaf : leaves) {
          auto t0 = Clock::now();
          sbn::FastChordSum fast(p, {q, th / 1000.0, leaf});
          double build_s = seconds_since(t0);
          double sf = 0;
          std::vector<double> t, c;
          for (int r = 0; r < reps; ++r) {
            auto t1 = Clock::now();
            double c0 = cpu_seconds();
            sf = fast.sum_and_gradient(p, gf);
            t.push_back(seconds_since(t1));
            c.push_back(cpu_seconds() - c0);
          }
          double sum_err = -1, e2_err = -1, grad_err = -1, tan_err = -1;
          if (exact) {
            double d2 = 0, g2 = 0, t2 = 0;  // d2: the exact gradient's tangential part
            for (size_t i = 0; i < n; ++i) {
              glm::dvec3 u(p.x[i], p.y[i], p.z[i]), e(ge.x[i], ge.y[i], ge.z[i]), f(gf.x[i], gf.y[i], gf.z[i]);
              glm::dvec3 d = f - e, dt = d - glm::dot(d, u) * u, et = e - glm::dot(e, u) * u;
              d2 += glm::dot(et, et), g2 += glm::dot(e, e), t2 += glm::dot(dt, dt);
            }
            sum_err = std::abs(sf - se) / se;
            double e2 = 4.0 / 3.0 - se / (double(n) * double(n));
            e2_err = std::abs(sf - se) / (double(n) * double(n)) / e2;
            grad_err = std::sqrt(t2 / d2), tan_err = std::sqrt(t2 / g2);
          }
          const auto& st = fast.stats();
          std::printf("%zu,%u,%.3f,%u,%.3e,%.3e,%.3e,%.3e,%zu,%zu,%.4g,%.4f,%.4f,%.4f,%.4f,%.4f\n", n, q, th / 1000.0,
                      leaf, sum_err, e2_err, grad_err, tan_err, st.near_pairs, st.far_pairs, st.kernel_evals, build_s,
                      median(t), exact_s, median(c), exact_cpu);
          std::fflush(stdout);
        }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return sbn::run_cli("sbn-fast-chord", run, argc, argv); }
