#pragma once
// Image comparison: SSIM (Wang, Bovik, Sheikh, Simoncelli 2004) and RMSE.
#include <cstdint>
#include <vector>

#include "render/image.h"

namespace sbn::render {

// Mean SSIM of two single-channel images with values in [0, dynamic_range], as in Wang et
// al.'s reference code: 11x11 Gaussian window (sigma 1.5, normalised to sum 1), K1 = 0.01,
// K2 = 0.03, local statistics in double, the SSIM map averaged over the window positions
// that lie fully inside the image ("valid"). Throws std::invalid_argument if the sizes
// differ or an image is smaller than the window.
double ssim(const std::vector<float>& a, const std::vector<float>& b, uint32_t width, uint32_t height,
            double dynamic_range = 1.0);

// Root mean square difference over all pixels and channels.
double rmse(const Image& a, const Image& b);

struct Comparison {
  double ssim = 0.0;  // on the luma of the tone-mapped images (tone_mapped_luma)
  double rmse = 0.0;  // on the linear images
};
Comparison compare(const Image& a, const Image& b, float exposure);

}  // namespace sbn::render
