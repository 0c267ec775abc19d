#include "render/reference.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>
#include <queue>
#include <stdexcept>

namespace sbn::render {

namespace {

// A rectangle of sub-texels [x0, x0 + w) x [y0, y0 + h) and what it sums to.
struct Cell {
  uint32_t x0, y0, w, h;
  glm::dvec3 energy{0.0};     // radiance x solid angle, rgb
  glm::dvec3 lum_dir{0.0};    // sum of luminance x solid angle x direction
  glm::dvec3 omega_dir{0.0};  // sum of solid angle x direction (for a black cell)
  double priority = 0.0;      // luminance energy x angular size
  bool operator<(const Cell& o) const { return priority < o.priority; }
};

class Grid {
 public:
  Grid(const Image& env, uint32_t s) : env_(env), fw_(env.width * s), fh_(env.height * s) {
    for (uint32_t y = 0; y < fh_; ++y) {
      double a = std::numbers::pi * y / fh_, b = std::numbers::pi * (y + 1) / fh_,
             c = std::numbers::pi * (y + 0.5) / fh_;
      row_omega_.push_back((2.0 * std::numbers::pi / fw_) * (std::cos(a) - std::cos(b)));
      row_sin_edge_.push_back(std::max(std::sin(a), std::sin(b)));
      row_v_.push_back((y + 0.5) / fh_);
      row_sc_.push_back({std::sin(c), std::cos(c)});
    }
    for (uint32_t x = 0; x < fw_; ++x) {
      double p = 2.0 * std::numbers::pi * (x + 0.5) / fw_;
      col_u_.push_back((x + 0.5) / fw_);
      col_sc_.push_back({std::sin(p), std::cos(p)});
    }
  }
  uint32_t width() const { return fw_; }
  uint32_t height() const { return fh_; }

  Cell make(uint32_t x0, uint32_t y0, uint32_t w, uint32_t h) const {
    Cell c{x0, y0, w, h};
    double lum = 0.0, max_sin = 0.0;
    for (uint32_t y = y0; y < y0 + h; ++y) {
      max_sin = std::max(max_sin, row_sin_edge_[y]);
      const double omega = row_omega_[y], st = row_sc_[y].first, ct = row_sc_[y].second;
      for (uint32_t x = x0; x < x0 + w; ++x) {
        glm::dvec3 d(st * col_sc_[x].first, ct, -st * col_sc_[x].second);  // sky.h's convention
        glm::dvec3 e = bilinear_env(env_, col_u_[x], row_v_[y]) * omega;
        double l = 0.2126 * e.x + 0.7152 * e.y + 0.0722 * e.z;
        c.energy += e;
        c.lum_dir += l * d;
        c.omega_dir += omega * d;
        lum += l;
      }
    }
    if (2 * y0 <= fh_ && fh_ <= 2 * (y0 + h)) max_sin = 1.0;  // the cell spans the equator
    double extent = std::max(std::numbers::pi * h / fh_, 2.0 * std::numbers::pi * w / fw_ * max_sin);
    c.priority = lum * extent;
    return c;
  }

 private:
  const Image& env_;
  uint32_t fw_, fh_;
  std::vector<double> row_omega_, row_sin_edge_, row_v_, col_u_;
  std::vector<std::pair<double, double>> row_sc_, col_sc_;
};

}  // namespace

glm::dvec3 bilinear_env(const Image& env, double u, double v) {
  const int w = int(env.width), h = int(env.height);
  double px = u * w - 0.5, py = v * h - 0.5;
  double fx = px - std::floor(px), fy = py - std::floor(py);
  int x0 = int(std::floor(px)), y0 = int(std::floor(py));
  int xa = x0 < 0 ? x0 + w : (x0 >= w ? x0 - w : x0);
  int xb = xa + 1 >= w ? 0 : xa + 1;
  int ya = std::clamp(y0, 0, h - 1), yb = std::clamp(y0 + 1, 0, h - 1);
  auto texel = [&](int x, int y) {
    const float* t = &env.data[(size_t(y) * env.width + size_t(x)) * 3];
    // The renderer uploads max(0, texel).
    return glm::dvec3(std::max(0.0f, t[0]), std::max(0.0f, t[1]), std::max(0.0f, t[2]));
  };
  glm::dvec3 top = glm::mix(texel(xa, ya), texel(xb, ya), fx), bottom = glm::mix(texel(xa, yb), texel(xb, yb), fx);
  return glm::mix(top, bottom, fy);
}

Quadrature environment_quadrature(const Image& env, const QuadratureParams& p) {
  if (env.width == 0 || env.height == 0 || env.channels != 3)
    throw std::invalid_argument("the environment map is empty");
  if (p.directions == 0) throw std::invalid_argument("the reference needs at least one direction");
  if (p.subsamples < 1 || p.subsamples > 16) throw std::invalid_argument("sub-texels per side must be 1..16");
  // Enough sub-texels that cells can split where cos or visibility vary within a texel: at
  // least four per direction of the budget (a small map gets many per texel).
  uint32_t s = p.subsamples;
  while (s < 16 && uint64_t(env.width) * env.height * s * s < 4 * uint64_t(p.directions)) ++s;
  Grid grid(env, s);
  const uint32_t fw = grid.width(), fh = grid.height();
  // Root blocks: as many as leave room for splitting (at most a quarter of the budget).
  uint32_t block = 1;
  auto roots = [&](uint32_t b) { return uint64_t((fw + b - 1) / b) * ((fh + b - 1) / b); };
  while (roots(block) > std::max<uint64_t>(1, p.directions / 4)) block *= 2;
  std::priority_queue<Cell> open;
  std::vector<Cell> done;
  for (uint32_t y = 0; y < fh; y += block)
    for (uint32_t x = 0; x < fw; x += block)
      open.push(grid.make(x, y, std::min(block, fw - x), std::min(block, fh - y)));
  // Split the cell with the most luminance x size while the budget allows.
  while (!open.empty() && open.top().priority > 0.0) {
    Cell c = open.top();
    if (c.w == 1 && c.h == 1) {
      open.pop();
      done.push_back(c);
      continue;
    }
    const uint32_t parts = (c.w > 1 ? 2 : 1) * (c.h > 1 ? 2 : 1);
    if (open.size() + done.size() + parts - 1 > p.directions) break;
    open.pop();
    const uint32_t wl = c.w > 1 ? c.w / 2 : c.w, hl = c.h > 1 ? c.h / 2 : c.h;
    for (uint32_t j = 0; j < (c.h > 1 ? 2u : 1u); ++j)
      for (uint32_t i = 0; i < (c.w > 1 ? 2u : 1u); ++i)
        open.push(grid.make(c.x0 + i * wl, c.y0 + j * hl, i ? c.w - wl : wl, j ? c.h - hl : hl));
  }
  for (; !open.empty(); open.pop()) done.push_back(open.top());
  Quadrature q;
  for (const Cell& c : done) {
    if (!(c.energy.x > 0.0 || c.energy.y > 0.0 || c.energy.z > 0.0)) continue;  // black: contributes nothing
    glm::dvec3 d = glm::length(c.lum_dir) > 0.0 ? c.lum_dir : c.omega_dir;
    d = glm::normalize(d);
    q.entries.push_back(glm::vec4(glm::vec3(d), 0.0f));
    q.entries.push_back(glm::vec4(glm::vec3(c.energy), 0.0f));
  }
  return q;
}

}  // namespace sbn::render
