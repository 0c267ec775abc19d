#pragma once
// The render shader variants sbn-render is built with: one SPIR-V module per point set and
// size, each compiled at build time from shaders/render/render.comp with the set's
// generated table header #included (src/render/render.cmake). The C++ side includes the
// same headers for the points it uploads on the storage-buffer path.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace sbn::render {

struct TableVariant {
  const char* name;  // "sbn_0064", "fibonacci_8192", "fibonacci_0032_buffer"
  const char* set;   // "sbn", "sbn-progressive", or a rendered set of src/sets/named_sets.def
  uint32_t n;        // directions
  bool in_buffer;    // the shader reads the table from binding 7 (else a const array)
  const float* xyz;  // 3 n floats: the header's points (upload for the buffer path)
  const uint32_t* spirv;
  size_t spirv_bytes;
  const char* header;        // the table header the shader was compiled with (absolute path)
  bool progressive = false;  // every prefix is a good set: renders any sample count up to n
};

const std::vector<TableVariant>& table_variants();

// The variant for (set, n) on the path the header chooses (buffer_path: the variant
// compiled with SBN_CONST_ARRAY_MAX_N 0, built for tests). Throws std::invalid_argument
// naming the sets and sizes that exist.
// A progressive set ("sbn-progressive") matches the smallest of its tables with at least n
// points; render it with RenderOptions::sample_count = n.
const TableVariant& find_variant(const std::string& set, uint32_t n, bool buffer_path = false);

}  // namespace sbn::render
