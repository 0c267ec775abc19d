#pragma once
// A check run on JSON text before any parser sees it: recursive parsers (tinygltf's value
// conversion, nlohmann's copies and dumps) use one stack frame per nesting level, so a
// 40 KB file of 20,000 nested brackets overflows the stack.
#include <cstddef>
#include <string>
#include <string_view>

namespace sbn {

// Deepest nesting any JSON file of this project needs is under 20; real glTF files stay
// under 30 even with deep extras.
inline constexpr size_t kMaxJsonDepth = 128;

// Empty when no array or object in `text` nests deeper than max_depth levels (brackets
// inside strings do not count), else a one-line reason naming the byte offset.
std::string json_depth_problem(std::string_view text, size_t max_depth = kMaxJsonDepth);

}  // namespace sbn
