// libFuzzer target: manifest parsing and verification on arbitrary manifest.json bytes,
// next to real table files (copied from tables/ by run_fuzzers.sh into $SBN_FUZZ_TABLES).
// Neither may crash; read_manifest either throws std::runtime_error or returns entries
// within range, and verify_manifest answers in lines that name what they concern.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "tables/manifest.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = [] {
    const char* dir = std::getenv("SBN_FUZZ_TABLES");
    if (!dir) std::abort();
    return std::string(dir) + "/manifest.json";
  }();
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f || std::fwrite(data, 1, size, f) != size || std::fclose(f) != 0) std::abort();
  bool parsed = false;
  try {
    sbn::Manifest m = sbn::read_manifest(path);
    parsed = true;
    for (const auto& e : m.tables)
      if (e.n == 0 || e.n > sbn::kTableMaxN || !(e.qs >= 0) || e.bin.empty() || e.bin.find('/') != std::string::npos)
        std::abort();
  } catch (const std::runtime_error& e) {
    if (std::string(e.what()).rfind(path + ": ", 0) != 0) std::abort();
  }
  std::vector<std::string> problems = sbn::verify_manifest(path);
  if (!parsed && problems.empty()) std::abort();  // what cannot be read cannot verify
  for (const auto& p : problems)
    if (p.empty()) std::abort();
  return 0;
}
