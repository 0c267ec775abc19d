#pragma once
// Octahedral encoding of unit vectors into 32 bits (two int16 snorm); decode_oct32 in
// table_loader.h is its inverse.
#include <cstdint>

namespace sbn {

// Of the four roundings of the octahedral coordinates, returns the code whose decoded
// vector is closest to v (the "precise" variant of Cigolle et al. 2014).
// v must be non-zero and finite.
uint32_t encode_oct32(const float v[3]);

}  // namespace sbn
