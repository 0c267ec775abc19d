#pragma once
// Points as the pair sums take them (simulation/chord_sum.h), for the tests that call the
// sums directly; as given, not renormalised.
#include "sets/point_set.h"
#include "simulation/chord_sum.h"

namespace sbn::test {

inline Soa to_soa(const Points& p) {
  Soa s(p.size());
  for (size_t i = 0; i < p.size(); ++i) s.x[i] = p[i].x, s.y[i] = p[i].y, s.z[i] = p[i].z;
  return s;
}

}  // namespace sbn::test
