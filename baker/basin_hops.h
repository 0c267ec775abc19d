#pragma once
// Basin hopping: perturb the lowest minimum so far, descend again, keep the result if it is
// lower. A random start's minimum is one of very many of eq. 4 (from N = 256 up they are all
// hexagonal crystals with defect chains, docs/structure.md), and a hop of 0.3 mean spacings
// reaches other nearby basins while smaller ones fall back into the same one
// (docs/best-known.md).
#include <cstdint>

#include "sets/point_set.h"

namespace sbn {

// Hops tried at size n: many where a descent costs a fraction of a second, few where it
// costs minutes.
uint32_t basin_hops(uint32_t n);

// Independent chains of hops at size n, each from one of the lowest minima the starts reached:
// up to N = 512 one chain is a matter of luck (two chains from minima 2e-5 apart ended 5e-5
// apart at 512), and hops cost seconds there.
uint32_t hop_chains(uint32_t n);

// Every point moved by an isotropic Gaussian of sigma_spacings mean spacings sqrt(4 pi / N)
// per coordinate, then renormalised. The Gaussians are Box-Muller pairs of the project's
// seeded generator, so the same seed gives the same points everywhere.
Points jittered(const Points& points, double sigma_spacings, uint64_t seed);

}  // namespace sbn
