#include "sphere_delaunay.h"

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace sbn {

std::vector<Triangle> sphere_delaunay(const Points& unit) {
  if (unit.size() < 4) throw std::runtime_error("sphere_delaunay: needs at least 4 points");
  std::vector<coordT> xyz;
  xyz.reserve(3 * unit.size());
  for (const auto& p : unit) xyz.insert(xyz.end(), {p.x, p.y, p.z});
  qhT qh_storage;
  qhT* qh = &qh_storage;
  qh_zero(qh, stderr);
  // "Qt": triangulated output, so four cospherical points still give two triangles.
  char options[] = "qhull Qt";
  FILE* quiet = std::fopen("/dev/null", "w");
  int rc = qh_new_qhull(qh, 3, int(unit.size()), xyz.data(), False, options, nullptr, quiet ? quiet : stderr);
  std::vector<Triangle> out;
  if (rc == 0) {
    facetT* facet;
    FORALLfacets {
      Triangle t{};
      int k = 0;
      vertexT *vertex, **vertexp;
      FOREACHvertex_(facet->vertices) {
        if (k < 3) t[size_t(k)] = uint32_t(qh_pointid(qh, vertex->point));
        ++k;
      }
      if (k != 3) {
        rc = -1;
        break;
      }
      std::sort(t.begin(), t.end());
      out.push_back(t);
    }
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0, totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  if (quiet) std::fclose(quiet);
  if (rc != 0) throw std::runtime_error("sphere_delaunay: qhull failed (code " + std::to_string(rc) + ")");
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::pair<uint32_t, uint32_t>> delaunay_edges(const std::vector<Triangle>& triangles) {
  std::vector<std::pair<uint32_t, uint32_t>> e;
  e.reserve(3 * triangles.size());
  for (const auto& t : triangles) e.insert(e.end(), {{t[0], t[1]}, {t[1], t[2]}, {t[0], t[2]}});
  std::sort(e.begin(), e.end());
  e.erase(std::unique(e.begin(), e.end()), e.end());
  return e;
}

CrystalFigures crystal_figures(size_t n, const std::vector<std::pair<uint32_t, uint32_t>>& edges) {
  CrystalFigures f;
  if (n == 0) return f;
  std::vector<uint32_t> degree(n, 0);
  for (const auto& [a, b] : edges) ++degree[a], ++degree[b];
  for (uint32_t d : degree) f.defects += d != 6;
  f.six_share = double(n - f.defects) / double(n);
  std::vector<char> chained(n, 0);
  for (const auto& [a, b] : edges)
    if (degree[a] != 6 && degree[b] != 6) chained[a] = chained[b] = 1;
  size_t in_chains = 0;
  for (size_t i = 0; i < n; ++i) in_chains += chained[i];
  f.defects_in_chains = f.defects ? double(in_chains) / double(f.defects) : 0;
  return f;
}

}  // namespace sbn
