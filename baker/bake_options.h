#pragma once
// sbn-bake's command line: what to bake, where, and with which settings. Parsed and checked
// before the device opens, so bad input costs no time.
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "cli/args.h"
#include "simulation/progressive_build.h"
#include "tuner.h"

namespace sbn {

struct BakeOptions {
  std::vector<uint32_t> sizes;          // with the refinement parents the sizes above 4096 need
  std::vector<uint32_t> parents_added;  // sizes added as parents, not asked for (refined_start.h)
  std::string sizes_spec;               // --sizes as given, for the regenerating command
  std::string out;                      // --out as given
  std::string out_arg;                  // --out as one shell word, as the regenerating command writes it
  bool force = false;
  bool progressive = false;
  TuneSettings settings;
  // Where the published starts are read (public_starts.h); empty: none.
  std::string starts_dir;
  ProgressiveOptions progressive_options;
  // The flags that change the result (" --law cosine ..."); they go into every regenerating
  // command.
  std::string setting_flags;
};

// The option and flag names sbn-bake accepts (without the device options).
std::set<std::string> bake_option_names();
std::set<std::string> bake_flag_names();

// Throws UsageError for a missing or bad option.
BakeOptions parse_bake_options(const Args& args);

// `word` as one POSIX shell word: as it is when it holds only characters the shell leaves
// alone, else in single quotes (a ' inside as '\'').
std::string shell_word(const std::string& word);

}  // namespace sbn
