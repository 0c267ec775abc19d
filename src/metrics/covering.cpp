#include "metrics/covering.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include <glm/vec2.hpp>

#include "metrics/point_grid.h"
#include "sets/basic_sets.h"

namespace sbn {
namespace {

constexpr double kBound = 1e4;  // half-width of the starting square in the gnomonic plane

struct Line {  // a.y <= b
  glm::dvec2 a;
  double b;
};

// A convex polygon as its vertices, each with the line of the edge leaving it. Vertices are
// always solved from two lines, never interpolated along an edge: interpolating from the
// 1e4-sized starting square would cost ~4 digits.
struct Vertex {
  glm::dvec2 y;
  Line out;
};
using Poly = std::vector<Vertex>;

// Where the edge p->q (on line l) crosses line m; dp, dq: signed distances of p, q from m.
glm::dvec2 meet(const Vertex& p, const Vertex& q, const Line& m, double dp, double dq) {
  const Line& l = p.out;
  double det = l.a.x * m.a.y - l.a.y * m.a.x;
  if (std::fabs(det) > 1e-9 * glm::length(l.a) * glm::length(m.a))
    return {(l.b * m.a.y - m.b * l.a.y) / det, (l.a.x * m.b - m.a.x * l.b) / det};
  return p.y + (q.y - p.y) * (dp / (dp - dq));  // nearly parallel: interpolation is the better-posed one
}

// Keeps the part with c.a.y <= c.b (Sutherland-Hodgman for one line).
void clip(Poly& poly, Poly& out, const Line& c) {
  out.clear();
  const size_t m = poly.size();
  for (size_t k = 0; k < m; ++k) {
    const Vertex &p = poly[k], &q = poly[(k + 1) % m];
    double dp = glm::dot(c.a, p.y) - c.b, dq = glm::dot(c.a, q.y) - c.b;
    if (dp <= 0) {
      out.push_back({p.y, dq > 0 && dp == 0 ? c : p.out});  // on the clip line and leaving: follow it
      if (dp < 0 && dq > 0) out.push_back({meet(p, q, c, dp, dq), c});
    } else if (dq < 0) {
      out.push_back({meet(p, q, c, dp, dq), p.out});
    }
  }
  poly.swap(out);
}

struct Cell {
  double angle;  // farthest vertex from the cell's point
  glm::dvec3 vertex;
  bool bounded;  // false: the cell reaches the starting square (a hole of ~90 deg or more)
};

// Voronoi cell of p (index i) from the neighbours within chord rho, grown until it is provably
// complete: a point that clips a cell of angular extent t lies within chord 2 sin(t) of p.
Cell voronoi_cell(const Points& pts, const PointGrid& grid, uint32_t i, double rho, Poly& poly, Poly& tmp) {
  const glm::dvec3 p = pts[i];
  glm::dvec3 helper = std::fabs(p.x) < 0.6 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  glm::dvec3 e1 = glm::normalize(glm::cross(p, helper)), e2 = glm::cross(p, e1);
  for (;;) {
    poly = {{{-kBound, -kBound}, {{0, -1}, kBound}},  // counter-clockwise; each vertex's outgoing edge
            {{kBound, -kBound}, {{1, 0}, kBound}},
            {{kBound, kBound}, {{0, 1}, kBound}},
            {{-kBound, kBound}, {{-1, 0}, kBound}}};
    grid.for_each_within(p, rho, [&](uint32_t j) {
      glm::dvec3 d = p - pts[j];
      double b = 0.5 * (d.x * d.x + d.y * d.y + d.z * d.z);  // 1 - p.q without cancellation
      if (b == 0.0 || poly.empty()) return;                  // p itself, or a coincident point
      clip(poly, tmp, {{glm::dot(pts[j], e1), glm::dot(pts[j], e2)}, b});
    });
    Cell c{0.0, p, true};
    double r2 = 0.0;
    for (const auto& v : poly) {
      const glm::dvec2 y = v.y;
      if (std::max(std::fabs(y.x), std::fabs(y.y)) >= kBound * (1 - 1e-12)) c.bounded = false;
      double yy = y.x * y.x + y.y * y.y;
      if (yy > r2) r2 = yy, c.vertex = glm::normalize(p + y.x * e1 + y.y * e2);
    }
    c.angle = std::atan(std::sqrt(r2));
    double need = 2.0 * std::sin(c.angle);  // chord of 2 * angle (angle < pi/2 here)
    if (rho >= 2.0 || need <= rho) return c;
    rho = std::min(2.0, need * (1 + 1e-9) + 1e-12);
  }
}

}  // namespace

Covering covering_radius(const Points& points) {
  const long n = long(points.size());
  if (n == 0) return {std::numbers::pi, {0, 0, 1}, true};
  const double spacing = std::sqrt(4 * std::numbers::pi / n);
  PointGrid grid(points, 2 * spacing);
  std::vector<Cell> cells(n);
#pragma omp parallel
  {
    Poly poly, tmp;
#pragma omp for schedule(dynamic, 64)
    for (long i = 0; i < n; ++i)
      cells[i] = voronoi_cell(points, grid, uint32_t(i), std::min(2.0, 3 * spacing), poly, tmp);
  }
  Covering best{-1.0, {0, 0, 1}, true};
  for (const auto& c : cells) {  // in index order: deterministic
    if (!c.bounded) return covering_radius_probe(points, 1u << 16);
    if (c.angle > best.radius) best = {c.angle, c.vertex, true};
  }
  return best;
}

Covering covering_radius_probe(const Points& points, uint32_t probes) {
  const long n = long(points.size());
  const Points q = fibonacci_points(probes);
  const double spacing = std::sqrt(4 * std::numbers::pi / std::max<long>(n, 1));
  PointGrid grid(points, 2 * spacing);
  std::vector<double> nearest(q.size());
#pragma omp parallel for schedule(dynamic, 256)
  for (long k = 0; k < long(q.size()); ++k) {
    double best = std::numeric_limits<double>::infinity();
    for (double rho = std::min(2.0, spacing);; rho = std::min(2.0, 2 * rho)) {
      grid.for_each_within(q[k], rho, [&](uint32_t j) {
        glm::dvec3 d = q[k] - points[j];
        best = std::min(best, d.x * d.x + d.y * d.y + d.z * d.z);
      });
      if (best <= rho * rho || rho >= 2.0) break;  // the nearest point lies inside the searched ball
    }
    nearest[k] = 2.0 * std::asin(std::min(1.0, std::sqrt(best) / 2.0));
  }
  Covering c{-1.0, {0, 0, 1}, false};
  for (size_t k = 0; k < q.size(); ++k)
    if (nearest[k] > c.radius) c = {nearest[k], q[k], false};
  return c;
}

double mesh_ratio(double covering_radius, double separation) {
  if (!std::isfinite(separation)) return std::numeric_limits<double>::quiet_NaN();  // N < 2: no pairs
  return covering_radius / (separation / 2.0);                                      // coincident points: +infinity
}

}  // namespace sbn
