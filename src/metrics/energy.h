#pragma once
// The paper's quality metric (eq. 4): E_N = sqrt(4/3 - (1/N^2) sum_i sum_j |x_i - x_j|).
#include "sets/point_set.h"

namespace sbn {

// Points are renormalised in double first; double precision throughout. Distances come
// from the coordinate differences (not sqrt(2 - 2 dot), which cancels for close pairs);
// each row is summed on its own and the rows are added in order with compensated
// summation, so the result does not depend on the thread count and stays accurate at
// N = 16384.
double energy(const Points& points);

}  // namespace sbn
