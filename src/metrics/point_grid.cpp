#include "metrics/point_grid.h"

#include <algorithm>
#include <cmath>

namespace sbn {

PointGrid::PointGrid(const Points& points, double cell) : points_(&points) {
  g_ = int(std::clamp(std::floor(2.0 / cell), 1.0, 128.0));
  inv_h_ = g_ / 2.0;
  const size_t cells = size_t(g_) * g_ * g_;
  std::vector<uint32_t> cell_of(points.size());
  start_.assign(cells + 1, 0);
  for (size_t i = 0; i < points.size(); ++i) {
    const auto& p = points[i];
    cell_of[i] = uint32_t((size_t(index(p.x)) * g_ + index(p.y)) * g_ + index(p.z));
    ++start_[cell_of[i] + 1];
  }
  for (size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
  order_.resize(points.size());
  std::vector<uint32_t> fill(start_.begin(), start_.end() - 1);
  for (size_t i = 0; i < points.size(); ++i) order_[fill[cell_of[i]]++] = uint32_t(i);  // stable: ascending i
}

int PointGrid::index(double coord) const { return std::clamp(int(std::floor((coord + 1.0) * inv_h_)), 0, g_ - 1); }

}  // namespace sbn
