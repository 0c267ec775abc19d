#include "render/bvh.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>

namespace sbn::render {

namespace {

constexpr int kBins = 16;

struct Box {
  glm::vec3 lo{std::numeric_limits<float>::max()}, hi{-std::numeric_limits<float>::max()};
  void grow(const glm::vec3& p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  void grow(const Box& b) {
    lo = glm::min(lo, b.lo);
    hi = glm::max(hi, b.hi);
  }
  float area() const {
    glm::vec3 d = hi - lo;
    return d.x < 0.0f ? 0.0f : 2.0f * (d.x * d.y + d.y * d.z + d.z * d.x);
  }
};

struct Builder {
  const Scene& scene;
  uint32_t max_leaf;
  std::vector<Box> tri_box;
  std::vector<glm::vec3> centroid;
  Bvh bvh;

  uint32_t build(uint32_t begin, uint32_t end, uint32_t depth) {
    bvh.depth = std::max(bvh.depth, depth);
    Box box, cbox;
    for (uint32_t i = begin; i < end; ++i) {
      box.grow(tri_box[bvh.order[i]]);
      cbox.grow(centroid[bvh.order[i]]);
    }
    uint32_t self = uint32_t(bvh.nodes.size());
    bvh.nodes.push_back({box.lo, begin, box.hi, end - begin});
    uint32_t count = end - begin;
    if (count <= max_leaf || depth >= 60) return self;
    // Binned SAH over the longest-extent-first axes.
    float best_cost = std::numeric_limits<float>::max();
    int best_axis = -1, best_split = 0;
    for (int axis = 0; axis < 3; ++axis) {
      float lo = cbox.lo[axis], extent = cbox.hi[axis] - lo;
      if (!(extent > 0.0f)) continue;
      Box bins[kBins];
      uint32_t counts[kBins] = {};
      for (uint32_t i = begin; i < end; ++i) {
        int b = std::min(kBins - 1, int(kBins * (centroid[bvh.order[i]][axis] - lo) / extent));
        bins[b].grow(tri_box[bvh.order[i]]);
        ++counts[b];
      }
      Box left[kBins];
      uint32_t left_count[kBins];
      Box acc;
      uint32_t n = 0;
      for (int b = 0; b < kBins; ++b) {
        acc.grow(bins[b]);
        n += counts[b];
        left[b] = acc;
        left_count[b] = n;
      }
      acc = Box();
      n = 0;
      for (int b = kBins - 1; b > 0; --b) {
        acc.grow(bins[b]);
        n += counts[b];
        if (n == 0 || left_count[b - 1] == 0) continue;
        float cost = left[b - 1].area() * float(left_count[b - 1]) + acc.area() * float(n);
        if (cost < best_cost) {
          best_cost = cost;
          best_axis = axis;
          best_split = b;
        }
      }
    }
    if (best_axis < 0 || best_cost >= box.area() * float(count)) return self;  // a leaf is cheaper
    float lo = cbox.lo[best_axis], extent = cbox.hi[best_axis] - lo;
    uint32_t* first = bvh.order.data() + begin;
    uint32_t* mid = std::partition(first, bvh.order.data() + end, [&](uint32_t t) {
      return std::min(kBins - 1, int(kBins * (centroid[t][best_axis] - lo) / extent)) < best_split;
    });
    uint32_t split = uint32_t(mid - bvh.order.data());
    if (split == begin || split == end) return self;
    bvh.nodes[self].count = 0;
    build(begin, split, depth + 1);
    uint32_t right = build(split, end, depth + 1);
    bvh.nodes[self].index = right;
    return self;
  }
};

bool hit_triangle(const Scene& s, uint32_t t, const Ray& r, float t_min, Hit* best) {
  const glm::vec3 &p0 = s.positions[3 * t], e1 = s.positions[3 * t + 1] - p0, e2 = s.positions[3 * t + 2] - p0;
  glm::vec3 pv = glm::cross(r.direction, e2);
  float det = glm::dot(e1, pv);
  if (det == 0.0f) return false;
  float inv = 1.0f / det;
  glm::vec3 tv = r.origin - p0;
  float b1 = glm::dot(tv, pv) * inv;
  if (b1 < 0.0f || b1 > 1.0f) return false;
  glm::vec3 qv = glm::cross(tv, e1);
  float b2 = glm::dot(r.direction, qv) * inv;
  if (b2 < 0.0f || b1 + b2 > 1.0f) return false;
  float d = glm::dot(e2, qv) * inv;
  if (!(d > t_min && d < best->t)) return false;
  *best = Hit{true, d, b1, b2, t};
  return true;
}

bool hit_box(const BvhNode& n, const Ray& r, const glm::vec3& inv, float t_min, float t_max) {
  glm::vec3 a = (n.lo - r.origin) * inv, b = (n.hi - r.origin) * inv;
  glm::vec3 lo = glm::min(a, b), hi = glm::max(a, b);
  float enter = std::max(std::max(lo.x, lo.y), std::max(lo.z, t_min));
  float leave = std::min(std::min(hi.x, hi.y), std::min(hi.z, t_max));
  return enter <= leave;
}

}  // namespace

Bvh build_bvh(const Scene& scene, uint32_t max_leaf_size) {
  Builder b{scene, std::max(1u, max_leaf_size), {}, {}, {}};
  const uint32_t n = uint32_t(scene.triangle_count());
  b.tri_box.resize(n);
  b.centroid.resize(n);
  b.bvh.order.resize(n);
  for (uint32_t t = 0; t < n; ++t) {
    for (int k = 0; k < 3; ++k) b.tri_box[t].grow(scene.positions[3 * t + uint32_t(k)]);
    b.centroid[t] = 0.5f * (b.tri_box[t].lo + b.tri_box[t].hi);
    b.bvh.order[t] = t;
  }
  if (n == 0) {
    b.bvh.nodes.push_back({glm::vec3(0.0f), 0, glm::vec3(-1.0f), 0});  // empty box, hit by no ray
    b.bvh.depth = 1;
    return std::move(b.bvh);
  }
  b.build(0, n, 1);
  return std::move(b.bvh);
}

Hit intersect_bvh(const Scene& scene, const Bvh& bvh, const Ray& ray, float t_min, float t_max) {
  Hit best;
  best.t = t_max;
  if (bvh.order.empty()) return best;
  glm::vec3 d = ray.direction;
  for (int k = 0; k < 3; ++k)
    if (d[k] == 0.0f) d[k] = 1e-30f;
  glm::vec3 inv = 1.0f / d;
  std::vector<uint32_t> stack{0};
  while (!stack.empty()) {
    uint32_t i = stack.back();
    stack.pop_back();
    const BvhNode& n = bvh.nodes[i];
    if (!hit_box(n, ray, inv, t_min, best.t)) continue;
    if (n.count) {
      for (uint32_t k = 0; k < n.count; ++k) hit_triangle(scene, bvh.order[n.index + k], ray, t_min, &best);
    } else {
      stack.push_back(n.index);
      stack.push_back(i + 1);
    }
  }
  return best;
}

Hit intersect_all(const Scene& scene, const Ray& ray, float t_min, float t_max) {
  Hit best;
  best.t = t_max;
  for (uint32_t t = 0; t < scene.triangle_count(); ++t) hit_triangle(scene, t, ray, t_min, &best);
  return best;
}

}  // namespace sbn::render
