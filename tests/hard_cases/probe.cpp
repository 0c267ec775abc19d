// hard_cases_probe: the heavy measurements behind docs/numerics.md (built, not run by ctest).
// Every mode prints one line per case; docs/numerics.md quotes them with the command.
//   tiny ENGINE ITERATIONS TOLERANCE SEEDS QS...   known optima N = 2..12 from SEEDS random
//        starts (ENGINE gpu|cpu; QS 0 = default, old = the N >= 16 formula without the
//        antipode rounding, -Q = charge Q without it)
//   evolve ENGINE N QS ITERATIONS EVERY [SEED] [DT]  dot error along one run
//   small ENGINE ITERATIONS TOLERANCE SEEDS [RADIUS] [N0] [N1]  convergence for N0..N1
//        (RADIUS: antipode radius, -1 automatic, -2 (qs dt)^2 at every N)
//   seeds N [COUNT]                                where each random seed ends, both engines
//   drift ENGINE N ITERATIONS EVERY [LAW] [SEED] [RADIUS]  energy and norms of a long run
//   sum [N...]                                     force error and cost of each summation
//   angle                                          float32 angle errors for close pairs
//   tiny-cosine                                    the cosine law at N = 2..12
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <numbers>
#include <string>

#include "device/device.h"
#include "device/instance.h"
#include "hard_cases.h"
#include "metrics/energy.h"
#include "sets/basic_sets.h"
#include "simulation/cpu_twin.h"
#include "simulation/gpu_simulation.h"
#include "simulation/simulation.h"

using namespace sbn;

namespace {
std::unique_ptr<Instance> g_instance;
std::unique_ptr<Device> g_device;
const Device& device() {
  if (!g_device) {
    g_instance = std::make_unique<Instance>(false);
    g_device = std::make_unique<Device>(*g_instance);
  }
  return *g_device;
}
// The engine named on the command line ("gpu" or "cpu").
std::unique_ptr<Simulation> simulation(const std::string& engine, const SimParams& p, const Points& start) {
  Engine e = parse_engine(engine);
  return make_simulation(e, e == Engine::Gpu ? &device() : nullptr, p, start);
}
double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

int tiny(int argc, char** argv) {
  std::string engine = argc > 2 ? argv[2] : "gpu";
  uint32_t iters = argc > 3 ? uint32_t(std::atol(argv[3])) : 20000;
  double tol = argc > 4 ? std::atof(argv[4]) : 1e-7;
  int seeds = argc > 5 ? std::atoi(argv[5]) : 5;
  // QS: 0 = default; "old" = the N >= 16 formula without the antipode rounding (the settings
  // before the tiny-N case); negative = that charge without the rounding.
  std::vector<double> qss;
  const double kOld = -1e300;
  for (int k = 6; k < argc; ++k) qss.push_back(std::string(argv[k]) == "old" ? kOld : std::atof(argv[k]));
  if (qss.empty()) qss.push_back(0.0);
  for (double qs : qss)
    for (uint32_t n : {2u, 3u, 4u, 5u, 6u, 12u}) {
      double worst = 0.0, worst_step = 0.0, t0 = now();
      uint32_t max_it = 0, conv = 0, wrong = 0;
      for (int seed = 1; seed <= seeds; ++seed) {
        SimParams p;
        p.qs = qs;
        if (qs < 0) {
          p.qs = qs == kOld ? large_n_qs(n) : -qs;
          p.antipode_radius = 0.0;
        }
        p.tolerance = tol;
        auto sim = simulation(engine, p, random_points(n, seed));
        RunResult r = sim->run(iters);
        Points x = sim->positions();
        double e = hard::dot_error(x);
        if (e > 1e-2)
          ++wrong;
        else
          worst = std::max(worst, e);
        worst_step = std::max(worst_step, r.last_max_step);
        max_it = std::max(max_it, r.iterations);
        conv += r.reason == StopReason::Converged;
        if (e > 1e-3 && seeds <= 5) {
          std::printf("   N=%u seed %d: dot error %.2e, 1/theta energy %.9f, dots", n, seed, e,
                      hard::inverse_theta_energy(x));
          for (double d : hard::pair_dots(x)) std::printf(" %.4f", d);
          std::printf("\n");
        }
      }
      std::printf(
          "%s qs=%-8g%s N=%-2u other minimum %2u/%d, else worst dot error %.2e  converged %d/%d  max iterations %u  worst last step %.2e  (%.2fs)\n",
          engine.c_str(),
          qs > 0       ? qs
          : qs == kOld ? large_n_qs(n)
          : qs < 0     ? -qs
                       : default_qs(n, Law::InverseSquare),
          qs < 0 ? " (no rounding)" : "", n, wrong, seeds, worst, conv, seeds, max_it, worst_step, now() - t0);
    }
  return 0;
}
// Dot error every `every` iterations of one run.
int evolve(int argc, char** argv) {
  std::string engine = argv[2];
  uint32_t n = uint32_t(std::atol(argv[3]));
  double qs = std::atof(argv[4]);
  uint32_t iters = uint32_t(std::atol(argv[5])), every = uint32_t(std::atol(argv[6]));
  int seed = argc > 7 ? std::atoi(argv[7]) : 1;
  double dt = argc > 8 ? std::atof(argv[8]) : 1e-3;
  SimParams p;
  p.qs = qs;
  p.dt = dt;
  p.tolerance = 0;
  auto sim = simulation(engine, p, random_points(n, seed));
  for (uint32_t it = 0; it < iters; it += every) {
    RunResult r = sim->run(every);
    Points x = sim->positions();
    std::printf("%7u dot error %.3e last step %.3e 1/theta energy %.12f\n", it + every, hard::dot_error(x),
                r.last_max_step, hard::inverse_theta_energy(x));
  }
  return 0;
}
// N = 7..20 (no known optimum here): does every seed converge, and to how many energies?
int small(int argc, char** argv) {
  std::string engine = argc > 2 ? argv[2] : "cpu";
  uint32_t iters = argc > 3 ? uint32_t(std::atol(argv[3])) : 20000;
  double tol = argc > 4 ? std::atof(argv[4]) : 1e-9;
  int seeds = argc > 5 ? std::atoi(argv[5]) : 10;
  double radius = argc > 6 ? std::atof(argv[6]) : -1.0;  // -2: (qs dt)^2 at every N
  uint32_t n0 = argc > 7 ? uint32_t(std::atol(argv[7])) : 7, n1 = argc > 8 ? uint32_t(std::atol(argv[8])) : 20;
  for (uint32_t n = n0; n <= n1; ++n) {
    double emin = INFINITY, emax = 0, step = 0, e4min = INFINITY, e4max = 0;
    uint32_t conv = 0, its = 0;
    for (int seed = 1; seed <= seeds; ++seed) {
      SimParams p;
      p.tolerance = tol;
      p.antipode_radius = radius == -2.0 ? rounded_antipode_radius(default_qs(n, p.law), p.dt) : radius;
      auto sim = simulation(engine, p, random_points(n, seed));
      RunResult r = sim->run(iters);
      Points x = sim->positions();
      double u = hard::inverse_theta_energy(x), e4 = energy(x);
      e4min = std::min(e4min, e4), e4max = std::max(e4max, e4);
      emin = std::min(emin, u), emax = std::max(emax, u), step = std::max(step, r.last_max_step);
      conv += r.reason == StopReason::Converged;
      its = std::max(its, r.iterations);
    }
    std::printf(
        "%s N=%-4u qs=%-7.4g converged %2u/%d max iterations %5u worst last step %.2e  sum 1/theta min %.9f max %.9f  E min %.6e max %.6e\n",
        engine.c_str(), n, default_qs(n, Law::InverseSquare), conv, seeds, its, step, emin, emax, e4min, e4max);
  }
  return 0;
}
// Per seed: where a default run from random_points(N, seed) ends.
int seeds_mode(int argc, char** argv) {
  uint32_t n = uint32_t(std::atol(argv[2]));
  int count = argc > 3 ? std::atoi(argv[3]) : 10;
  for (int seed = 1; seed <= count; ++seed) {
    SimParams p;
    p.tolerance = 2e-8;
    GpuSimulation g(device(), p, random_points(n, seed));
    RunResult rg = g.run(6000);
    p.tolerance = 1e-9;
    CpuSimulation c(p, random_points(n, seed));
    RunResult rc = c.run(20000);
    std::printf("N=%u seed %2d: gpu dot error %.2e (%u it) cpu %.2e (%u it)\n", n, seed, hard::dot_error(g.positions()),
                rg.iterations, hard::dot_error(c.positions()), rc.iterations);
  }
  return 0;
}
// Energy and norms every `every` iterations of a run that never stops early.
int drift(int argc, char** argv) {
  std::string engine = argv[2];
  uint32_t n = uint32_t(std::atol(argv[3])), iters = uint32_t(std::atol(argv[4])), every = uint32_t(std::atol(argv[5]));
  Law law = argc > 6 ? parse_law(argv[6]) : Law::InverseSquare;
  int seed = argc > 7 ? std::atoi(argv[7]) : 1;
  SimParams p;
  p.law = law;
  p.tolerance = 0.0;
  p.antipode_radius = argc > 8 ? std::atof(argv[8]) : -1.0;
  auto sim = simulation(engine, p, random_points(n, seed));
  double t0 = now(), e_first = 0, e_max_after = 0, e_min_after = INFINITY;
  for (uint32_t it = every; it <= iters; it += every) {
    RunResult r = sim->run(every);
    Points x = sim->positions();
    double worst_norm = 0;
    hard::all_finite_unit(x, 1.0, &worst_norm);
    double e = energy(x);
    if (it == every)
      e_first = e;
    else
      e_max_after = std::max(e_max_after, e), e_min_after = std::min(e_min_after, e);
    std::printf("%s %s N=%u %7u iterations: E = %.12e  max| |x|-1 | = %.2e  last step %.2e\n", engine.c_str(),
                std::string(law_name(law)).c_str(), n, it, e, worst_norm, r.last_max_step);
  }
  std::printf("after the first sample: E max - E first = %.3e (relative %.3e), E min - E first = %.3e  (%.1fs)\n",
              e_max_after - e_first, (e_max_after - e_first) / e_first, e_min_after - e_first, now() - t0);
  return 0;
}
// Force error of each summation against the double twin (max |a_gpu - a_cpu| / max |a_cpu|,
// and in brackets the median over particles of |a_gpu,i - a_cpu,i| / |a_cpu,i|), and its
// cost per iteration (best of 5 interleaved rounds).
int sum(int argc, char** argv) {
  std::vector<uint32_t> sizes;
  for (int k = 2; k < argc; ++k) sizes.push_back(uint32_t(std::atol(argv[k])));
  if (sizes.empty()) sizes = {1024, 4096, 16384};
  const Summation kinds[3] = {Summation::Plain, Summation::Blocked, Summation::BlockedKahan};
  const char* names[3] = {"plain", "blocked", "blocked+Kahan"};
  std::printf("device: %s\n", device().name().c_str());
  for (Law law : {Law::InverseSquare, Law::Cosine, Law::CosineAll})
    for (uint32_t n : sizes) {
      Points x = random_points(n, 7);
      for (auto& p : x) p = glm::dvec3(glm::vec3(p));
      SimParams params;
      params.law = law;
      params.qs = 3.0;
      params.tolerance = 0.0;
      double err[3], med[3], best[3] = {INFINITY, INFINITY, INFINITY};
      std::vector<std::unique_ptr<GpuSimulation>> sims;
      for (int k = 0; k < 3; ++k) sims.push_back(std::make_unique<GpuSimulation>(device(), params, x, 64, kinds[k]));
      double t0 = now();
      auto ref = cpu_accelerations(sims[0]->positions(), law, params.qs);  // the device's float32 positions
      double twin_s = now() - t0;
      for (int k = 0; k < 3; ++k) {
        auto a = sims[k]->accelerations();
        err[k] = hard::relative_force_error(a, ref);
        std::vector<double> per(n);  // |a_gpu,i - a_cpu,i| / |a_cpu,i|
        for (uint32_t i = 0; i < n; ++i) per[i] = glm::length(a[i] - ref[i]) / glm::length(ref[i]);
        std::nth_element(per.begin(), per.begin() + n / 2, per.end());
        med[k] = per[n / 2];
        sims[k]->run(1);  // warm-up: lavapipe compiles at the first dispatch
      }
      const uint32_t iters = n >= 16384 ? 2 : n >= 4096 ? 8 : 40;
      for (int rep = 0; rep < 5; ++rep)
        for (int k = 0; k < 3; ++k) best[k] = std::min(best[k], sims[k]->run(iters).device_seconds / iters);
      std::printf("law=%-14s N=%-5u", std::string(law_name(law)).c_str(), n);
      for (int k = 0; k < 3; ++k)
        std::printf("  %s %.2e [median %.1e] (%.1f ms/it)", names[k], err[k], med[k], best[k] * 1e3);
      std::printf("  [twin %.1f s]\n", twin_s);
      std::fflush(stdout);
    }
  return 0;
}

// Worst relative angle error of float32 formulas for close pairs (cf. precision_test.cpp).
int angle(int, char**) {
  const int pairs = 20000;
  Points base = random_points(pairs, 17), dirs = random_points(pairs, 18);
  std::printf(
      "theta   acos(dot)  atan2(|x_j x x_i|, dot)  atan2(|(x_j - x_i) x x_i|, dot)   (worst relative error, %d float32 pairs)\n",
      pairs);
  for (double theta : {1e-1, 1e-2, 1e-3, 3e-4, 1e-4, 1e-5, 1e-6, 1e-7}) {
    double wa = 0, wp = 0, we = 0;
    for (int k = 0; k < pairs; ++k) {
      glm::dvec3 t = glm::normalize(glm::cross(base[k], dirs[k]));
      glm::vec3 a(base[k]), b(std::cos(theta) * base[k] + std::sin(theta) * t);
      hard::AngleErrors e = hard::angles(a, b);
      wa = std::max(wa, std::abs(e.acos_dot - e.reference) / e.reference);
      wp = std::max(wp, std::abs(e.atan2_plain - e.reference) / e.reference);
      we = std::max(we, std::abs(e.atan2_exact - e.reference) / e.reference);
    }
    std::printf("%.0e  %9.2e  %23.2e  %31.2e\n", theta, wa, wp, we);
  }
  return 0;
}
// The cosine (hemisphere) law at tiny N: where does it end, is the end a known optimum?
int tiny_cosine(int, char**) {
  for (uint32_t n : {2u, 3u, 4u, 5u, 6u, 12u})
    for (int seed = 1; seed <= 3; ++seed) {
      SimParams p;
      p.law = Law::Cosine;
      p.tolerance = 1e-9;
      CpuSimulation c(p, random_points(n, seed));
      RunResult r = c.run(20000);
      std::vector<double> d = hard::pair_dots(c.positions());
      std::printf(
          "cosine N=%-2u seed %d: %s after %u iterations, largest pair dot %.4f (min angle %.2f deg), "
          "dot error vs the inverse-square optimum %.2e\n",
          n, seed, std::string(stop_reason_name(r.reason)).c_str(), r.iterations, d.back(),
          std::acos(d.back()) * 180 / std::numbers::pi, hard::dot_error(c.positions()));
    }
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  std::string mode = argc > 1 ? argv[1] : "";
  if (mode == "tiny") return tiny(argc, argv);
  if (mode == "evolve") return evolve(argc, argv);
  if (mode == "small") return small(argc, argv);
  if (mode == "seeds") return seeds_mode(argc, argv);
  if (mode == "drift") return drift(argc, argv);
  if (mode == "sum") return sum(argc, argv);
  if (mode == "tiny-cosine") return tiny_cosine(argc, argv);
  if (mode == "angle") return angle(argc, argv);
  std::fprintf(stderr,
               "usage: hard_cases_probe tiny|evolve|small|seeds|drift|sum|angle ... (see the top of probe.cpp)\n");
  return 2;
}
