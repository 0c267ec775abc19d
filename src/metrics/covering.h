#pragma once
// Covering radius: the largest geodesic distance from any point of the sphere to its nearest
// set point (the radius of the biggest empty cap), and the mesh ratio built from it.
#include <cstdint>

#include "sets/point_set.h"

namespace sbn {

struct Covering {
  double radius;    // radians
  glm::dvec3 hole;  // a point of the sphere at that distance from the set (the hole's centre)
  bool exact;       // false: the fallback probe estimate (a lower bound) was used
};

// Exact up to rounding (~1e-15 rad) whenever the radius is below atan(1e4) ~ 89.994 deg:
// the farthest point is a vertex of some spherical Voronoi cell, so each cell is built by
// clipping a polygon in the gnomonic (tangent-plane) projection at its point, where Voronoi
// bisectors are straight lines, with the neighbours that can reach it (a neighbour farther
// than twice the cell's current extent cannot clip it). O(N) with a bucket grid, OpenMP.
// Larger holes (N < 4, or all points in one hemisphere) fall back to
// covering_radius_probe with 2^16 probes and exact = false. Coincident points count once.
Covering covering_radius(const Points& points);

// Lower bound: the largest nearest-point distance over `probes` spherical Fibonacci probe
// points. Its deficit is at most the probe set's own covering radius (~sqrt(4.4 / probes)).
Covering covering_radius_probe(const Points& points, uint32_t probes);

// Mesh ratio: covering radius / (separation / 2); >= 1 for every set, 2/sqrt(3) ~ 1.155 for a
// hexagonal lattice. NaN when the separation is infinite (N < 2), +infinity for coincident points.
double mesh_ratio(double covering_radius, double separation);

}  // namespace sbn
