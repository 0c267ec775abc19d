#pragma once
// Minimal command-line parsing shared by the tools: "--name value" options and "--flag"
// switches, declared up front so unknown flags and missing values are errors.
#include <cstdint>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace sbn {

// A usage error: tools print "tool: message" and exit with code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// main() of a tool without Vulkan: runs body; any exception prints "tool: message" as one
// line on stderr and gives exit code 2 (bad usage and bad input alike).
int run_cli(const char* tool, int (*body)(int, char**), int argc, char** argv);

// "a,b,,c" -> {"a", "b", "c"}: the items of a comma list, empty ones dropped.
std::vector<std::string> split_list(const std::string& text);
// text as an integer in [min, max]; throws UsageError naming --option. (Args::integer and
// Args::integer_list use it; tools call it for parts of a value, e.g. the N of "SET:N".)
uint64_t parse_integer(const std::string& option, const std::string& text, uint64_t min, uint64_t max);
// Flushes stdout; if that or an earlier write failed, prints "tool: cannot write to standard
// output: ..." and returns 2 (or rc if it is already an error). Both wrappers call it.
int finish_stdout(const char* tool, int rc);
// SIGPIPE and SIGXFSZ ignored, so writes fail with an errno the tool reports (run_cli and
// run_tool call it first).
void ignore_write_signals();

class Args {
 public:
  // options: names that take a value; flags: names that don't (both without "--").
  Args(int argc, char** argv, const std::set<std::string>& options, const std::set<std::string>& flags);
  bool has(const std::string& name) const { return values_.count(name) || flags_.count(name); }
  std::string get(const std::string& name, const std::string& fallback) const;
  // Number parsers that reject trailing junk and out-of-range values, naming the option.
  double number(const std::string& name, double fallback, double min, double max) const;
  uint64_t integer(const std::string& name, uint64_t fallback, uint64_t min, uint64_t max) const;
  // A comma list of integers in [min, max] ("32,64"; empty items dropped, as split_list
  // does), fallback if the option is absent. Throws UsageError naming the option and the bad
  // item, or if the list is empty.
  std::vector<uint32_t> integer_list(const std::string& name, const std::string& fallback, uint32_t min,
                                     uint32_t max) const;
  const std::vector<std::string>& positional() const { return positional_; }

 private:
  std::map<std::string, std::string> values_;
  std::set<std::string> flags_;
  std::vector<std::string> positional_;
};

}  // namespace sbn
