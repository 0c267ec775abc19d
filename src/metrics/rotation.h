#pragma once
// Uniformly random rotations (Haar measure on SO(3)) from the project's seeded generator.
#include <glm/mat3x3.hpp>

#include "sets/rng.h"

namespace sbn {

// Shoemake's method: a uniform unit quaternion from three uniforms, then its matrix.
glm::dmat3 random_rotation(Rng& rng);

}  // namespace sbn
