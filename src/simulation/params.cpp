#include "simulation/params.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "sets/rng.h"

namespace sbn {

std::string_view law_name(Law law) {
  switch (law) {
    case Law::InverseSquare: return "inverse-square";
    case Law::Cosine: return "cosine";
    case Law::CosineAll: return "cosine-all";
    case Law::Chord: return "chord";
  }
  return "?";
}

Law parse_law(std::string_view text) {
  for (Law l : {Law::InverseSquare, Law::Cosine, Law::CosineAll, Law::Chord})
    if (text == law_name(l)) return l;
  throw std::invalid_argument("unknown law '" + std::string(text) +
                              "' (expected inverse-square, cosine or cosine-all)");
}

double default_qs(uint32_t n, Law law) {
  // Empirical (docs/simulation.md): the stiffness of the inverse-square law grows like
  // qs^2 N^(3/2), so a fixed dt needs qs to fall with N; 10 at N = 1024 converges, 20
  // oscillates at the clamp D. The cosine laws are far softer and take the same value.
  // Below kTinyN the formula gives 140..490, which drives the antipodal pairs of the tiny
  // optima into a limit cycle at the step clamp D (docs/numerics.md); a fixed charge of
  // kTinyQs converges there. N >= kTinyN is unchanged (the baked tables depend on it).
  (void)law;
  if (n < kTinyN) return kTinyQs;
  return 10.0 * std::pow(1024.0 / double(n), 0.625);
}

double antipode_radius(const SimParams& p, uint32_t n, double qs) {
  if (p.antipode_radius >= 0.0) return p.antipode_radius;
  if (n >= kTinyN || p.law != Law::InverseSquare) return 0.0;
  return std::clamp((qs * p.dt) * (qs * p.dt), 1e-5, 1e-2);
}

void validate(const SimParams& p, uint32_t n) {
  auto bad = [](const std::string& what) { throw std::invalid_argument(what); };
  if (n < 2) bad("N must be at least 2");
  if (!(p.qs >= 0.0) || !(p.qs <= kMaxQs)) bad("qs must be a number in [0, 1e15]");
  if (!(p.dt >= kMinDt) || !(p.dt <= kMaxDt)) bad("dt must be a number in [1e-12, 1e6]");
  if (!(p.max_step > 0.0) || p.max_step > 0.25) bad("D (max step) must be in (0, 0.25] rad");
  if (!(p.damping >= 0.0) || p.damping > 1.0) bad("S (damping) must be in [0, 1]");
  if (!(p.tolerance >= 0.0) || !std::isfinite(p.tolerance)) bad("tolerance must be >= 0");
  if (std::isnan(p.antipode_radius) || p.antipode_radius > 1.0) bad("antipode radius must be <= 1");
}

double acceleration_cap(const SimParams& p) { return kAccelCapSteps * p.max_step / (p.dt * p.dt); }

// ---- Degenerate starts ----

namespace {

double chord(const glm::dvec3& a, const glm::dvec3& b) {
  glm::dvec3 d = a - b;
  return std::sqrt(glm::dot(d, d));
}

// marks[i] = 1 where some other point is closer than h (chord). Cells of side h on a grid
// over [-1, 1]^3, points sorted by cell: a close pair lies in the same or adjacent cells, and
// the search for a point stops at its first close neighbour, so even N copies of one point
// cost O(N log N).
std::vector<char> close_points(const Points& x, double h) {
  const size_t n = x.size();
  const int64_t cells = int64_t(std::floor(2.0 / h)) + 1;  // per axis, < 2^21 for h >= 1e-6
  auto cell = [&](double v) { return std::clamp(int64_t(std::floor((v + 1.0) / h)), int64_t(0), cells - 1); };
  auto key = [](int64_t i, int64_t j, int64_t k) { return uint64_t((i << 42) | (j << 21) | k); };
  std::vector<std::pair<uint64_t, uint32_t>> sorted(n);
  std::vector<int64_t> ci(n), cj(n), ck(n);
  for (size_t i = 0; i < n; ++i) {
    ci[i] = cell(x[i].x);
    cj[i] = cell(x[i].y);
    ck[i] = cell(x[i].z);
    sorted[i] = {key(ci[i], cj[i], ck[i]), uint32_t(i)};
  }
  std::sort(sorted.begin(), sorted.end());
  std::vector<char> marks(n, 0);
  for (size_t i = 0; i < n; ++i) {
    if (marks[i]) continue;
    bool found = false;
    for (int64_t di = -1; di <= 1 && !found; ++di)
      for (int64_t dj = -1; dj <= 1 && !found; ++dj)
        for (int64_t dk = -1; dk <= 1 && !found; ++dk) {
          int64_t a = ci[i] + di, b = cj[i] + dj, c = ck[i] + dk;
          if (a < 0 || b < 0 || c < 0 || a >= cells || b >= cells || c >= cells) continue;
          uint64_t k = key(a, b, c);
          auto it = std::lower_bound(sorted.begin(), sorted.end(), std::make_pair(k, uint32_t(0)));
          for (; it != sorted.end() && it->first == k; ++it) {
            uint32_t j = it->second;
            if (j != i && chord(x[i], x[j]) < h) {
              marks[i] = marks[j] = 1;
              found = true;
              break;
            }
          }
        }
  }
  return marks;
}

// True if N >= 4 and every point lies within h of the great circle through x[0] and the
// point least parallel to it (for N <= 3 every optimum lies on a great circle anyway).
bool on_one_great_circle(const Points& x, double h) {
  if (x.size() < 4) return false;
  glm::dvec3 best(0.0);
  double best_len = 0.0;
  for (const auto& p : x) {
    glm::dvec3 c = glm::cross(x[0], p);
    double l = glm::length(c);
    if (l > best_len) best_len = l, best = c;
  }
  if (!(best_len > h)) return false;  // all on the line through x[0]: duplicates, found apart
  glm::dvec3 normal = best / best_len;
  for (const auto& p : x)
    if (!(std::abs(glm::dot(normal, p)) < h)) return false;
  return true;
}

// x moved by a tangent offset of radius <= r, uniform in the disk, from a generator seeded by
// (round, index) only; + - * / sqrt only, so every IEEE platform gives the same bits.
glm::dvec3 jitter_point(const glm::dvec3& x, double r, uint32_t round, uint32_t index) {
  Rng seeder(0x5B4E6A1773D1CE5Dull ^ (uint64_t(round) << 32) ^ uint64_t(index));
  Rng rng(seeder.next_u64());
  double u, v;
  do {
    u = 2.0 * rng.uniform() - 1.0;
    v = 2.0 * rng.uniform() - 1.0;
  } while (u * u + v * v > 1.0);
  // Tangent basis: the coordinate axis least aligned with x, made orthogonal to it.
  glm::dvec3 ax = std::abs(x.x) <= std::abs(x.y) && std::abs(x.x) <= std::abs(x.z) ? glm::dvec3(1, 0, 0)
                  : std::abs(x.y) <= std::abs(x.z)                               ? glm::dvec3(0, 1, 0)
                                                                                 : glm::dvec3(0, 0, 1);
  glm::dvec3 e1 = glm::cross(x, ax);
  e1 /= std::sqrt(glm::dot(e1, e1));
  glm::dvec3 e2 = glm::cross(x, e1);
  glm::dvec3 y = x + r * (u * e1 + v * e2);
  return y / std::sqrt(glm::dot(y, y));
}

}  // namespace

double start_jitter(uint32_t n) { return std::max(1e-4, 10.0 * kStartResolution * std::sqrt(double(n))); }

Points prepare_start(const Points& start, StartReport* report) {
  StartReport rep;
  const uint32_t n = uint32_t(start.size());
  if (n < 2) throw std::invalid_argument("N must be at least 2");
  Points x = start;
  for (uint32_t i = 0; i < n; ++i) {
    const glm::dvec3& p = x[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw std::invalid_argument("start point " + std::to_string(i) + " has a non-finite coordinate");
    double l2 = glm::dot(p, p);
    if (!(l2 > 0.0)) throw std::invalid_argument("start point " + std::to_string(i) + " is the zero vector");
    if (std::abs(l2 - 1.0) > 1e-6) x[i] = p / std::sqrt(l2);  // float32 input (~1e-7 off) passes as is
  }
  const double r = start_jitter(n);
  std::vector<char> moved(n, 0);
  for (uint32_t round = 1;; ++round) {
    std::vector<char> close = close_points(x, kStartResolution);
    uint32_t count = uint32_t(std::count(close.begin(), close.end(), 1));
    bool planar = on_one_great_circle(x, kStartResolution);
    if (round == 1) {
      rep.close_points = count;
      rep.great_circle = planar;
    }
    if (count == 0 && !planar) break;
    if (round > 4)
      throw std::runtime_error("degenerate start: " + std::to_string(count) +
                               " points still coincident after 4 jitter rounds");
    for (uint32_t i = 0; i < n; ++i)
      if (planar || close[i]) {
        x[i] = jitter_point(x[i], r, round, i);
        moved[i] = 1;
      }
    rep.jittered = uint32_t(std::count(moved.begin(), moved.end(), 1));
    rep.rounds = round;
    rep.jitter = r;
  }
  if (report) *report = rep;
  return x;
}

std::string describe(const StartReport& r) {
  if (!r.changed()) return "start: not degenerate, used as given";
  char buf[200];
  std::snprintf(buf, sizeof buf, "start: %s%u coincident points; %u points jittered by up to %.1e rad (%u round%s)",
                r.great_circle ? "all on one great circle, " : "", r.close_points, r.jittered, r.jitter, r.rounds,
                r.rounds == 1 ? "" : "s");
  return buf;
}

std::string_view stop_reason_name(StopReason r) {
  return r == StopReason::Converged ? "converged" : "iteration-limit";
}

}  // namespace sbn
