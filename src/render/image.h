#pragma once
// Float images: OpenEXR in and out, tone mapping, 8-bit PNG out (stb_image_write).
#include <cstdint>
#include <string>
#include <vector>

namespace sbn::render {

struct Image {
  uint32_t width = 0, height = 0, channels = 3;
  std::vector<float> data;  // row-major, top row first, `channels` floats per pixel
  Image() = default;
  Image(uint32_t w, uint32_t h, uint32_t c = 3) : width(w), height(h), channels(c), data(size_t(w) * h * c, 0.0f) {}
  float& at(uint32_t x, uint32_t y, uint32_t c) { return data[(size_t(y) * width + x) * channels + c]; }
  float at(uint32_t x, uint32_t y, uint32_t c) const { return data[(size_t(y) * width + x) * channels + c]; }
};

// Reads R, G, B of an OpenEXR file (half, float or uint channels; a file with only Y is
// read as grey) over its data window. Throws std::runtime_error "PATH: problem" (one line)
// for a missing file, a file that is not OpenEXR, missing channels or non-finite pixels.
// The data window's width x height is checked against max_pixels before any pixel memory
// is allocated (a 131 KB header can declare 65536 x 16384 pixels, 12.6 GB as floats); only
// a regular file is opened (a FIFO is refused, not waited on).
inline constexpr uint64_t kDefaultMaxExrPixels = uint64_t(1) << 26;  // 8192 x 8192, 805 MB of RGB floats
Image read_exr(const std::string& path, uint64_t max_pixels = kDefaultMaxExrPixels);
// Why an environment map cannot light a scene (a negative, or a radiance so large that the
// estimator's sums overflow a float: above 1e30), or "" when it can.
std::string environment_problem(const Image& env);
// Writes an RGB image as OpenEXR (ZIP compression), float or half channels, atomically.
void write_exr(const Image& image, const std::string& path, bool half = false);
std::string encode_exr(const Image& image, bool half = false);  // the file's bytes

// The display mapping used for PNGs and for SSIM: exposure, Reinhard x / (1 + x) per
// channel, then the sRGB transfer curve. Result in [0, 1].
float tone_map(float linear, float exposure);
// Rec. 709 luma of the tone-mapped pixel (0.2126 R' + 0.7152 G' + 0.0722 B').
std::vector<float> tone_mapped_luma(const Image& image, float exposure);

// 8-bit RGB PNG of the tone-mapped image, written atomically.
void write_png(const Image& image, const std::string& path, float exposure);
std::string encode_png(const Image& image, float exposure);  // the file's bytes
// PNG file bytes of 8-bit RGBA pixels (row-major, top row first).
std::string encode_png_rgba8(uint32_t width, uint32_t height, const std::vector<uint8_t>& rgba);
std::string encode_png_rgb8(uint32_t width, uint32_t height, const std::vector<uint8_t>& rgb);

// Images placed left to right with `gap` pixels of `background` between them (all must
// have the same height and channel count).
Image side_by_side(const std::vector<Image>& images, uint32_t gap, float background);

}  // namespace sbn::render
