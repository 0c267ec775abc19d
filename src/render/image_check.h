#pragma once
// The gate in front of tinygltf's image decoder (stb_image 2.27 on Debian 12).
#include <cstddef>
#include <string>

namespace sbn::render {

// Empty when the bytes may go to the decoder, else why not: only PNG and JPEG are let
// through (the formats the renderer documents; stb's other decoders are more attack
// surface), and a JPEG whose Huffman table lists more than 256 codes is refused, since
// stb_image 2.27 writes past its tables on one (fixed upstream in 2.28; found by
// tests/fuzz/fuzz_gltf).
std::string image_problem(const unsigned char* bytes, size_t size);

}  // namespace sbn::render
