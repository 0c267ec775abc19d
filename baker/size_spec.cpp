#include "size_spec.h"

#include <algorithm>
#include <stdexcept>

namespace sbn {

namespace {

uint32_t parse_count(const std::string& text, const std::string& item) {
  auto bad = [&](const std::string& why) {
    throw std::invalid_argument("bad size '" + text + "' in '" + item + "': " + why);
  };
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) bad("not a positive integer");
  if (text.size() > 9) bad("larger than the maximum " + std::to_string(kMaxBakeSize));
  unsigned long v = std::stoul(text);
  if (v > kMaxBakeSize) bad("larger than the maximum " + std::to_string(kMaxBakeSize));
  return uint32_t(v);
}

void check_point_count(uint32_t n, const std::string& text, const std::string& item) {
  if (n < 2)
    throw std::invalid_argument("bad size '" + text + "' in '" + item + "': a point set needs at least 2 points");
}

}  // namespace

std::vector<uint32_t> parse_size_spec(const std::string& spec) {
  if (spec.empty()) throw std::invalid_argument("empty size list");
  std::vector<uint32_t> sizes;
  size_t start = 0;
  while (start <= spec.size()) {
    size_t comma = spec.find(',', start);
    std::string item = spec.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (item.empty()) throw std::invalid_argument("empty item in size list '" + spec + "'");
    size_t dots = item.find("..");
    if (dots == std::string::npos) {
      uint32_t n = parse_count(item, item);
      check_point_count(n, item, item);
      sizes.push_back(n);
    } else {
      std::string a_text = item.substr(0, dots), rest = item.substr(dots + 2), b_text = rest, s_text;
      size_t colon = rest.find(':');
      if (colon != std::string::npos) {
        b_text = rest.substr(0, colon);
        s_text = rest.substr(colon + 1);
      }
      uint32_t a = parse_count(a_text, item), b = parse_count(b_text, item);
      check_point_count(a, a_text, item);
      if (a > b) throw std::invalid_argument("bad range '" + item + "': start is above end");
      if (colon == std::string::npos) {
        for (uint64_t n = a; n <= b; n *= 2) sizes.push_back(uint32_t(n));
      } else {
        uint32_t step = parse_count(s_text, item);
        if (step == 0) throw std::invalid_argument("bad step '" + s_text + "' in '" + item + "': must be > 0");
        for (uint64_t n = a; n <= b; n += step) sizes.push_back(uint32_t(n));
      }
    }
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  std::sort(sizes.begin(), sizes.end());
  sizes.erase(std::unique(sizes.begin(), sizes.end()), sizes.end());
  return sizes;
}

}  // namespace sbn
