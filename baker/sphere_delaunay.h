#pragma once
// The Delaunay triangulation of points on the unit sphere, which is their convex hull
// (qhull, triangulated output), and the crystal figures read from it: how many points do not
// have six neighbours (the defects of the hexagonal order every eq. 4 minimum has) and how they
// cluster. Baker-only: the library package does not depend on qhull.
#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "sets/point_set.h"

namespace sbn {

using Triangle = std::array<uint32_t, 3>;

// Triangles of the hull, each with its indices ascending, the list sorted. Throws
// std::runtime_error if qhull fails (fewer than 4 points, all coplanar, ...).
std::vector<Triangle> sphere_delaunay(const Points& unit);

// The unordered edges of `triangles`, each (low, high), sorted, no duplicates.
std::vector<std::pair<uint32_t, uint32_t>> delaunay_edges(const std::vector<Triangle>& triangles);

struct CrystalFigures {
  uint32_t defects = 0;          // points with other than 6 Delaunay neighbours
  double six_share = 0;          // share of points with 6
  double defects_in_chains = 0;  // share of defects with a defect among their neighbours
};

CrystalFigures crystal_figures(size_t n, const std::vector<std::pair<uint32_t, uint32_t>>& edges);

}  // namespace sbn
