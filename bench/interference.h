#pragma once
// The benchmark shares its cores with whatever else runs (other builds and tests). A
// repetition is trusted only if, while it ran, the rest of the machine used almost no CPU:
// busy ticks of all CPUs (/proc/stat, steal included) minus this process's ticks
// (/proc/self/stat, all threads, lavapipe's included). Linux only; elsewhere every
// repetition counts as quiet.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

namespace sbn::bench {

struct Ticks {
  long long busy_all = 0;  // all CPUs: user + nice + system + irq + softirq + steal
  long long mine = 0;      // this process: utime + stime
  bool ok = false;
};

inline Ticks read_ticks() {
  Ticks t;
  std::ifstream stat("/proc/stat");
  std::string cpu;
  long long user, nice, system, idle, iowait, irq, softirq, steal;
  if (!(stat >> cpu >> user >> nice >> system >> idle >> iowait >> irq >> softirq >> steal) || cpu != "cpu") return t;
  t.busy_all = user + nice + system + irq + softirq + steal;
  std::ifstream self("/proc/self/stat");
  std::string line;
  if (!std::getline(self, line)) return t;
  auto close = line.rfind(')');
  if (close == std::string::npos) return t;
  std::istringstream rest(line.substr(close + 2));
  std::string field;
  // Fields after "(comm)": 3 state ... 14 utime, 15 stime.
  for (int i = 3; i <= 13; ++i) rest >> field;
  long long utime, stime;
  if (!(rest >> utime >> stime)) return t;
  t.mine = utime + stime;
  t.ok = true;
  return t;
}

struct QuietStats {
  int measured = 0;        // repetitions kept
  int retried = 0;         // repetitions thrown away because something else ran
  int noisy = 0;           // kept although still disturbed (retries or budget used up)
  double budget_s = 60.0;  // wall time all thrown-away repetitions together may take
};

// Runs `f` (returns the value to keep, e.g. ms per iteration) until a run sees the rest of
// the machine use at most `2 + 5%` of the CPU ticks that passed, or `max_retries` or the
// stats' time budget are used up (then the least disturbed run is kept).
template <class F>
double quiet_run(F&& f, QuietStats& stats, int max_retries) {
  static const double hz = double(sysconf(_SC_CLK_TCK));
  static const double cpus = double(sysconf(_SC_NPROCESSORS_ONLN));
  double best = 0.0;
  long long best_others = -1;
  for (int attempt = 0;; ++attempt) {
    Ticks a = read_ticks();
    auto t0 = std::chrono::steady_clock::now();
    double v = f();
    double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    Ticks b = read_ticks();
    if (!a.ok || !b.ok) {
      ++stats.measured;
      return v;
    }
    long long others = (b.busy_all - a.busy_all) - (b.mine - a.mine);
    if (best_others < 0 || others < best_others) {
      best_others = others;
      best = v;
    }
    if (others <= 2 + 0.05 * wall * hz * cpus) {
      ++stats.measured;
      return v;
    }
    if (attempt >= max_retries || stats.budget_s <= 0.0) {
      ++stats.measured;
      ++stats.noisy;
      return best;
    }
    ++stats.retried;
    stats.budget_s -= wall;
  }
}

}  // namespace sbn::bench
