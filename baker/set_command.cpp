#include "set_command.h"

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <vector>

#include "size_spec.h"

namespace sbn {

namespace {

const std::string kSeparator = " && ";

// The end of the shell word starting at i: a plain word ends at a space; a quoted one
// ('...' with each ' inside written '\'') at its closing quote.
size_t shell_word_end(const std::string& s, size_t i) {
  if (i >= s.size() || s[i] != '\'') return std::min(s.find(' ', i), s.size());
  for (size_t at = i + 1;;) {
    const size_t q = s.find('\'', at);
    if (q == std::string::npos) return std::string::npos;
    if (s.compare(q, 4, "'\\''") != 0) return q + 1;
    at = q + 4;
  }
}

std::optional<BakeCommand> parse(const std::string& command) {
  const std::string sizes = "sbn-bake --sizes ", out = " --out ";
  if (command.rfind(sizes, 0) != 0) return std::nullopt;
  const size_t spec_end = command.find(' ', sizes.size());
  if (spec_end == std::string::npos || command.compare(spec_end, out.size(), out) != 0) return std::nullopt;
  const size_t word = spec_end + out.size(), word_end = shell_word_end(command, word);
  if (word_end == std::string::npos || word_end == word) return std::nullopt;
  BakeCommand c{command.substr(sizes.size(), spec_end - sizes.size()), command.substr(word, word_end - word),
                command.substr(word_end)};
  if (!c.flags.empty() && c.flags[0] != ' ') return std::nullopt;
  return c;
}

std::vector<uint32_t> sizes_of(const std::string& spec) {
  try {
    std::vector<uint32_t> sizes = parse_size_spec(spec);
    std::sort(sizes.begin(), sizes.end());
    return sizes;
  } catch (const std::exception&) {
    return {};
  }
}

bool covers(const BakeCommand& part, const BakeCommand& run) {
  std::vector<uint32_t> have = sizes_of(part.sizes), want = sizes_of(run.sizes);
  return part.flags == run.flags && !want.empty() && std::includes(have.begin(), have.end(), want.begin(), want.end());
}

}  // namespace

std::string to_string(const BakeCommand& c) { return "sbn-bake --sizes " + c.sizes + " --out " + c.out + c.flags; }

std::string set_command_after(const std::string& previous, const BakeCommand& run, bool run_covers_set) {
  if (run_covers_set || previous.empty()) return to_string(run);
  std::string kept;
  bool covered = false;
  for (size_t at = 0;;) {
    const size_t next = previous.find(kSeparator, at);
    std::string part = previous.substr(at, next == std::string::npos ? std::string::npos : next - at);
    if (std::optional<BakeCommand> c = parse(part)) {
      c->out = run.out;
      covered = covered || covers(*c, run);
      part = to_string(*c);
    }
    kept += (kept.empty() ? "" : kSeparator) + part;
    if (next == std::string::npos) break;
    at = next + kSeparator.size();
  }
  return covered ? kept : kept + kSeparator + to_string(run);
}

}  // namespace sbn
