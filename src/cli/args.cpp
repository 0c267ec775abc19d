#include "cli/args.h"

#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>

namespace sbn {

int finish_stdout(const char* tool, int rc) {
  // Buffered output to a full disk or a closed pipe fails here, not at printf.
  if (std::fflush(stdout) != 0 || std::ferror(stdout)) {
    std::fprintf(stderr, "%s: cannot write to standard output: %s\n", tool, std::strerror(errno));
    return rc ? rc : 2;
  }
  return rc;
}

void ignore_write_signals() {
  // A closed pipe (sbn-table dump | head) and a file size limit (prlimit --fsize) then fail
  // the write with EPIPE / EFBIG, which the tools report in one line with exit 2, instead
  // of killing the process (exit 141, 153).
  std::signal(SIGPIPE, SIG_IGN);
  std::signal(SIGXFSZ, SIG_IGN);
}

int run_cli(const char* tool, int (*body)(int, char**), int argc, char** argv) {
  ignore_write_signals();
  try {
    return finish_stdout(tool, body(argc, argv));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", tool, e.what());
    return 2;
  }
}

Args::Args(int argc, char** argv, const std::set<std::string>& options, const std::set<std::string>& flags) {
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a.rfind("--", 0) != 0 || a == "--") {
      positional_.push_back(a);
      continue;
    }
    std::string name = a.substr(2), value;
    bool inline_value = false;
    if (auto eq = name.find('='); eq != std::string::npos) {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
      inline_value = true;
    }
    if (flags.count(name)) {
      if (inline_value) throw UsageError("--" + name + " takes no value");
      flags_.insert(name);
    } else if (options.count(name)) {
      if (!inline_value) {
        if (i + 1 >= argc) throw UsageError("--" + name + " needs a value");
        value = argv[++i];
      }
      values_[name] = value;
    } else {
      throw UsageError("unknown option --" + name + " (see --help)");
    }
  }
}

std::string Args::get(const std::string& name, const std::string& fallback) const {
  auto it = values_.find(name);
  return it == values_.end() ? fallback : it->second;
}

double Args::number(const std::string& name, double fallback, double min, double max) const {
  auto it = values_.find(name);
  if (it == values_.end()) return fallback;
  const char* s = it->second.c_str();
  char* end = nullptr;
  errno = 0;
  double v = std::strtod(s, &end);
  if (end == s || *end != '\0' || errno == ERANGE || !std::isfinite(v))
    throw UsageError("--" + name + ": '" + it->second + "' is not a number");
  if (v < min || v > max)
    throw UsageError("--" + name + ": " + it->second + " is out of range [" + std::to_string(min) + ", " +
                     std::to_string(max) + "]");
  return v;
}

uint64_t parse_integer(const std::string& name, const std::string& s, uint64_t min, uint64_t max) {
  if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos)
    throw UsageError("--" + name + ": '" + s + "' is not a non-negative integer");
  errno = 0;
  unsigned long long v = std::strtoull(s.c_str(), nullptr, 10);
  if (errno == ERANGE || v < min || v > max)
    throw UsageError("--" + name + ": " + s + " is out of range [" + std::to_string(min) + ", " + std::to_string(max) +
                     "]");
  return v;
}

uint64_t Args::integer(const std::string& name, uint64_t fallback, uint64_t min, uint64_t max) const {
  auto it = values_.find(name);
  return it == values_.end() ? fallback : parse_integer(name, it->second, min, max);
}

std::vector<uint32_t> Args::integer_list(const std::string& name, const std::string& fallback, uint32_t min,
                                         uint32_t max) const {
  std::vector<uint32_t> out;
  for (const std::string& item : split_list(get(name, fallback)))
    out.push_back(uint32_t(parse_integer(name, item, min, max)));
  if (out.empty()) throw UsageError("--" + name + " is empty");
  return out;
}

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

}  // namespace sbn
