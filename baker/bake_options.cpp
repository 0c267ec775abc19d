#include "bake_options.h"

#include <cctype>
#include <cstring>
#include <stdexcept>

#include <filesystem>

#include "progressive_bake.h"
#include "public_starts.h"
#include "refined_start.h"
#include "size_spec.h"

namespace sbn {

std::string shell_word(const std::string& word) {
  bool plain = !word.empty();
  for (char c : word) plain = plain && (std::isalnum(static_cast<unsigned char>(c)) || std::strchr("_./+-:@%,=", c));
  if (plain) return word;
  std::string q = "'";
  for (char c : word) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::set<std::string> bake_option_names() {
  return {"sizes", "out", "law", "iterations", "candidates", "seed", "descent-iterations", "hops", "starts"};
}

std::set<std::string> bake_flag_names() { return {"help", "force", "progressive"}; }

namespace {

// The name goes into every header's regenerating command: it is checked before any work.
void check_out_name(const std::string& out) {
  if (out.empty()) throw UsageError("--out: empty directory name");
  for (char c : out)
    if (c < 0x20 || c > 0x7e) throw UsageError("--out: the directory name must be printable ASCII");
  if (out.back() == '\\') throw UsageError("--out: the directory name must not end in '\\'");
  // The headers' comments are /* */: a "*/" in the name would end one.
  if (out.find("*/") != std::string::npos) throw UsageError("--out: the directory name must not contain '*/'");
}

std::string setting_flags(const Args& args, const TuneSettings& settings, bool progressive) {
  std::string flags;
  if (args.has("law")) flags += " --law " + std::string(law_name(settings.law));
  if (args.has("iterations")) flags += " --iterations " + std::to_string(settings.max_iterations);
  if (args.has("candidates")) flags += " --candidates " + std::to_string(settings.steps_per_start);
  if (args.has("seed")) flags += " --seed " + std::to_string(settings.seed);
  if (args.has("descent-iterations"))
    flags += " --descent-iterations " + std::to_string(settings.descent.max_iterations);
  if (args.has("hops")) flags += " --hops " + std::to_string(*settings.hops);
  // The default directory is left out: the command would differ between checkouts.
  if (args.has("starts")) flags += " --starts " + shell_word(args.get("starts", ""));
  if (progressive) flags += " --progressive";
  return flags;
}

}  // namespace

BakeOptions parse_bake_options(const Args& args) {
  if (!args.has("sizes")) throw UsageError("--sizes is required (e.g. --sizes 32..4096)");
  BakeOptions o;
  o.sizes_spec = args.get("sizes", "");
  try {
    o.sizes = parse_size_spec(o.sizes_spec);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--sizes: ") + e.what());
  }
  o.progressive = args.has("progressive");
  // Above fast_above a size starts from the table of a quarter its size: bake those first.
  if (!o.progressive) o.sizes = with_refinement_parents(o.sizes, TuneSettings{}.fast_above, o.parents_added);
  o.out = args.get("out", "tables");
  check_out_name(o.out);
  o.out_arg = shell_word(o.out);
  TuneSettings& s = o.settings;
  s.law = parse_law(args.get("law", "inverse-square"));
  s.max_iterations = uint32_t(args.integer("iterations", s.max_iterations, 1, 1000000));
  s.steps_per_start = uint32_t(args.integer("candidates", s.steps_per_start, 1, 64));
  s.seed = args.integer("seed", s.seed, 0, UINT64_MAX);
  s.descent.max_iterations = uint32_t(args.integer("descent-iterations", s.descent.max_iterations, 1, 1000000));
  if (args.has("hops")) s.hops = uint32_t(args.integer("hops", 0, 0, 100000));
  o.starts_dir = args.get("starts", default_public_starts_dir());
  if (o.starts_dir == "none")
    o.starts_dir.clear();
  else if (!std::filesystem::is_directory(o.starts_dir) && args.has("starts"))
    throw UsageError("--starts: '" + o.starts_dir + "' is not a directory ('none' bakes without published starts)");
  o.force = args.has("force");
  o.progressive = args.has("progressive");
  if (o.progressive && (args.has("law") || args.has("iterations") || args.has("candidates")))
    throw UsageError("--progressive uses no dynamics: --law, --iterations and --candidates do not apply");
  if (o.progressive && (args.has("hops") || args.has("starts")))
    throw UsageError("--progressive builds its own order: --hops and --starts do not apply");
  o.progressive_options = default_progressive_options();
  o.progressive_options.seed = s.seed;
  if (args.has("descent-iterations")) o.progressive_options.descent.max_iterations = s.descent.max_iterations;
  o.setting_flags = setting_flags(args, s, o.progressive);
  return o;
}

}  // namespace sbn
