#pragma once
// PNG and JPEG decoding for glTF textures, with libpng and libjpeg-turbo: libraries that
// are kept up for hostile input (stb_image 2.27, which tinygltf would use, writes past
// its Huffman tables on a 22-byte JPEG). The declared size is checked before any pixel
// memory is allocated.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace sbn::render {

struct DecodedImage {
  uint32_t width = 0, height = 0;
  int components = 0;           // 1 grey, 2 grey + alpha, 3 RGB, 4 RGBA
  int bits = 8;                 // 8, or 16 (little-endian samples)
  std::vector<uint8_t> pixels;  // row-major, top row first
};

// Decodes a PNG or JPEG (told apart by the signature). Throws std::runtime_error with a
// one-line reason for anything else, for a corrupt or truncated file, a warning from the
// decoder (treated as corruption), a progressive JPEG of more than 1000 scans, or a
// declared width x height above max_pixels (checked before the pixels are allocated).
DecodedImage decode_image(const unsigned char* bytes, size_t size, uint64_t max_pixels);

}  // namespace sbn::render
