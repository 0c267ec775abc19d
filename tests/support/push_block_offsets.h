#pragma once
// Reads from a SPIR-V module the byte offsets glslang gave the members of its push-constant
// block, so a test can hold the host's struct (offsetof) against what the shader reads.
#include <cstddef>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <vector>

namespace sbn::test {

inline std::vector<uint32_t> push_block_offsets(const uint32_t* words, size_t bytes) {
  constexpr uint32_t kOpTypePointer = 32, kOpVariable = 59, kOpMemberDecorate = 72;
  constexpr uint32_t kPushConstant = 9, kOffset = 35;
  const size_t count = bytes / 4;
  std::map<uint32_t, uint32_t> pointee;                      // pointer type id -> pointed-to type id
  std::map<uint32_t, std::map<uint32_t, uint32_t>> offsets;  // struct id -> member -> offset
  uint32_t push_pointer = 0;
  for (size_t at = 5; at < count;) {  // 5 header words
    const uint32_t length = words[at] >> 16, op = words[at] & 0xffff;
    if (length == 0 || at + length > count) throw std::runtime_error("malformed SPIR-V");
    const uint32_t* w = words + at;
    if (op == kOpTypePointer && length >= 4) pointee[w[1]] = w[3];
    if (op == kOpVariable && length >= 4 && w[3] == kPushConstant) push_pointer = w[1];
    if (op == kOpMemberDecorate && length >= 5 && w[3] == kOffset) offsets[w[1]][w[2]] = w[4];
    at += length;
  }
  if (!push_pointer || !pointee.count(push_pointer)) throw std::runtime_error("no push-constant block");
  std::vector<uint32_t> out;
  for (const auto& [member, offset] : offsets[pointee[push_pointer]]) {
    if (member != out.size()) throw std::runtime_error("push-constant member without an offset");
    out.push_back(offset);
  }
  return out;
}

}  // namespace sbn::test
