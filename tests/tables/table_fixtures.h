#pragma once
// Shared helpers for the table tests: a deterministic test table, and running external
// tools (compilers, sbn-table). Scratch directories and glslang: tests/support/.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "support/glsl_compile.h"
#include "support/scratch_dir.h"
#include "tables/table.h"

namespace sbn::test {

// Spherical Fibonacci points, rounded to float: a valid table of any size, no RNG needed.
inline Table fibonacci_table(uint32_t n, Encoding encoding = Encoding::Float32) {
  Table t;
  t.n = n;
  t.qs = 105.25;
  t.energy = 0.0140101234567;
  t.law = "inverse-square";
  t.encoding = encoding;
  const double golden = (1.0 + std::sqrt(5.0)) / 2.0, pi = std::numbers::pi;
  for (uint32_t i = 0; i < n; ++i) {
    double z = 1.0 - (2.0 * i + 1.0) / n, r = std::sqrt(1.0 - z * z), phi = 2.0 * pi * i / golden;
    t.xyz.insert(t.xyz.end(), {float(r * std::cos(phi)), float(r * std::sin(phi)), float(z)});
  }
  return t;
}

// Scratch directories: support/scratch_dir.h.
inline ScratchDir scratch_dir() { return ScratchDir("sbn-tables"); }

inline void write_text(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// Runs a shell command; returns its exit code, stdout+stderr in *output.
inline int run_command(const std::string& command, std::string* output = nullptr) {
  FILE* p = popen((command + " 2>&1").c_str(), "r");
  if (!p) return -1;
  std::string text;
  char buf[4096];
  while (size_t got = fread(buf, 1, sizeof buf, p)) text.append(buf, got);
  int status = pclose(p);
  if (output) *output = text;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

inline uint32_t bits(float f) { return std::bit_cast<uint32_t>(f); }

}  // namespace sbn::test
