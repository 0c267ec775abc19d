// libFuzzer target: the image readers on arbitrary bytes: decode_image (libpng,
// libjpeg-turbo) with a pixel limit, and read_exr (OpenEXR) on the same bytes as a file.
// Neither may crash, read out of bounds or allocate past the limit: every bad image is a
// std::runtime_error, and an accepted one has the size it declares, within the limit.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "render/image.h"
#include "render/image_decode.h"

namespace {

constexpr uint64_t kMaxPixels = uint64_t(1) << 22;  // 2048 x 2048: -rss_limit_mb=2048 holds

const std::string& exr_path() {
  static const std::string path = [] {
    std::string base = std::getenv("TMPDIR") ? std::getenv("TMPDIR") : "/tmp";
    return base + "/sbn-fuzz-image-" + std::to_string(getpid()) + ".exr";
  }();
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    sbn::render::DecodedImage d = sbn::render::decode_image(data, size, kMaxPixels);
    if (uint64_t(d.width) * d.height > kMaxPixels || d.pixels.size() < size_t(d.width) * d.height) std::abort();
  } catch (const std::runtime_error&) {
  }
  if (size >= 4 && data[0] == 0x76 && data[1] == 0x2f && data[2] == 0x31 && data[3] == 0x01) {
    FILE* f = std::fopen(exr_path().c_str(), "wb");
    if (!f || std::fwrite(data, 1, size, f) != size || std::fclose(f) != 0) std::abort();
    try {
      sbn::render::Image img = sbn::render::read_exr(exr_path(), kMaxPixels);
      if (uint64_t(img.width) * img.height > kMaxPixels) std::abort();
    } catch (const std::runtime_error&) {
    }
  }
  return 0;
}
