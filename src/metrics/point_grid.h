#pragma once
// A uniform 3D bucket grid over [-1,1]^3 for range queries on sphere points, so metrics
// that only need near neighbours (covering radius, probes) cost O(N) instead of O(N^2).
#include <cstdint>
#include <vector>

#include "sets/point_set.h"

namespace sbn {

class PointGrid {
 public:
  // cell: the wanted cell side (chord units); capped so the grid stays at most 128^3.
  PointGrid(const Points& points, double cell);

  // Calls f(j) for every point j with |p_j - c| <= chord, in a fixed order.
  template <class F>
  void for_each_within(const glm::dvec3& c, double chord, F&& f) const {
    int lo[3], hi[3];
    for (int a = 0; a < 3; ++a) {
      lo[a] = index(c[a] - chord);
      hi[a] = index(c[a] + chord);
    }
    const double r2 = chord * chord;
    for (int x = lo[0]; x <= hi[0]; ++x)
      for (int y = lo[1]; y <= hi[1]; ++y)
        for (int z = lo[2]; z <= hi[2]; ++z) {
          size_t cell = (size_t(x) * g_ + y) * g_ + z;
          for (uint32_t k = start_[cell]; k < start_[cell + 1]; ++k) {
            uint32_t j = order_[k];
            glm::dvec3 d = (*points_)[j] - c;
            if (d.x * d.x + d.y * d.y + d.z * d.z <= r2) f(j);
          }
        }
  }

 private:
  int index(double coord) const;
  const Points* points_;
  int g_;
  double inv_h_;
  std::vector<uint32_t> start_, order_;
};

}  // namespace sbn
