#pragma once
// The structure measure of metrics/structure.h for the sizes above 4096, where its brute-force
// parts cost too much (the neighbour pairs and antipodes O(N^2), the spectrum O(N^2 l): hours
// at N = 65536). Neighbour memory and antipodal fraction from a bucket grid, the same numbers
// as the brute-force ones; the spectral roughness is not computed (it catches constructions,
// and these sizes start from seeded random points only).
#include <cstdint>

#include "metrics/structure.h"
#include "sets/point_set.h"

namespace sbn {

// Equal to neighbour_memory(now, start, k) (same pairs, same ties by index).
double neighbour_memory_local(const Points& now, const Points& start, uint32_t k = 6);

// Equal to antipodal_fraction(points).
double antipodal_fraction_local(const Points& points);

// As measure_structure with the roughness not measured (roughness -1, not judged); needs the start.
StructureReport measure_structure_large(const Points& points, const Points& start);

}  // namespace sbn
