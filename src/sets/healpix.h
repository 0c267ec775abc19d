#pragma once
// HEALPix pixel centres (Gorski et al. 2005, ring scheme): 12 Nside^2 equal-area pixels on
// 4 Nside - 1 iso-latitude rings.
#include <cstdint>
#include <string>

#include "sets/point_set.h"

namespace sbn {

// Nside with 12 Nside^2 == n, or 0 when n is not of that form.
uint32_t healpix_nside(uint32_t n);

// The valid sizes nearest n (one below, one above), as text for error messages.
std::string healpix_sizes_near(uint32_t n);

// Centres in ring order, north to south, phi ascending within a ring. Ring i (1-based from
// the north) has z = 1 - i^2/(3 Nside^2) and 4i pixels in the polar caps (i < Nside), and
// z = 4/3 - 2i/(3 Nside) and 4 Nside pixels in the equatorial belt (Nside <= i <= 3 Nside);
// the south cap mirrors the north. Throws std::invalid_argument if n != 12 Nside^2.
Points healpix_points(uint32_t n);

}  // namespace sbn
