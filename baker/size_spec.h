#pragma once
// The --sizes syntax of sbn-bake: comma-separated items, each N, A..B (A, 2A, 4A, ... up
// to B) or A..B:S (A, A+S, ... up to B). The result is sorted, without repeats.
#include <cstdint>
#include <string>
#include <vector>

namespace sbn {

constexpr uint32_t kMaxBakeSize = 65536;

// Throws std::invalid_argument whose message names the bad part of the spec.
std::vector<uint32_t> parse_size_spec(const std::string& spec);

}  // namespace sbn
