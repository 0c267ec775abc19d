#include "render/image_check.h"

#include <cstring>

namespace sbn::render {

namespace {

// Every FF C4 in the file is treated as a DHT segment and checked the way stb_image reads
// one: tables of (class/id byte, 16 counts, sum-of-counts values). Checking every
// occurrence, not just the markers a strict parser would find, covers whatever stb's own
// marker search lands on.
std::string huffman_problem(const unsigned char* p, size_t size) {
  for (size_t at = 0; at + 4 <= size; ++at) {
    if (p[at] != 0xFF || p[at + 1] != 0xC4) continue;
    long left = long(p[at + 2]) << 8 | p[at + 3];
    left -= 2;
    size_t i = at + 4;
    while (left > 0 && i + 17 <= size) {
      int n = 0;
      for (int k = 0; k < 16; ++k) n += p[i + 1 + size_t(k)];
      if (n > 256) return "corrupt JPEG: a Huffman table lists " + std::to_string(n) + " codes (at most 256)";
      i += 17 + size_t(n);
      left -= 17 + n;
    }
  }
  return "";
}

}  // namespace

std::string image_problem(const unsigned char* bytes, size_t size) {
  static const unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  static const unsigned char kJpeg[3] = {0xFF, 0xD8, 0xFF};
  if (size >= 8 && std::memcmp(bytes, kPng, 8) == 0) return "";
  if (size >= 3 && std::memcmp(bytes, kJpeg, 3) == 0) return huffman_problem(bytes, size);
  return "not a PNG or JPEG image";
}

}  // namespace sbn::render
