#pragma once
// The regenerating command a table set records (manifest "command", sbn_tables.h) after a
// bake. A bake of some of a set's tables must not put its own command there: that command
// would not rebuild the rest of the set.
#include <string>

namespace sbn {

// A bake command as sbn-bake writes it: "sbn-bake --sizes SPEC --out WORD FLAGS", WORD one
// shell word (bake_options.h shell_word).
struct BakeCommand {
  std::string sizes, out, flags;  // flags: "" or " --seed 2 ...", as written
};

// The set's command after a bake. previous: the set's command before it (empty if none),
// " && "-joined parts; run: this bake's command; run_covers_set: the bake was asked for every
// table the set now holds. Parts of previous that are bake commands are given the run's --out
// (a set copied to another directory is rebuilt there). Returns run if it covers the set or
// there was no command; else those parts if one of them covers the run (the same flags and
// every size of its --sizes); else those parts, " && ", run.
std::string set_command_after(const std::string& previous, const BakeCommand& run, bool run_covers_set);

std::string to_string(const BakeCommand& c);

}  // namespace sbn
