#pragma once
// A point set on the unit sphere, in double precision (what generators produce and metrics read).
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <vector>

namespace sbn {

using Points = std::vector<glm::dvec3>;

}  // namespace sbn
