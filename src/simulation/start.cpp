#include "simulation/start.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>
#include <vector>

#include "sets/rng.h"

namespace sbn {

namespace {

constexpr uint32_t kJitterRounds = 4;  // rounds of jitter before the start is refused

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
                  : std::abs(x.y) <= std::abs(x.z)                                 ? glm::dvec3(0, 1, 0)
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
    if (round > kJitterRounds)
      throw std::runtime_error("degenerate start: " + std::to_string(count) + " points still coincident after " +
                               std::to_string(kJitterRounds) + " jitter rounds");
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

}  // namespace sbn
