#pragma once
// Compiles a GLSL shader at test time with the build's glslangValidator (SBN_GLSLANG, a
// compile definition of the test target): the tests' one way to turn source text into SPIR-V.
#include <sys/wait.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#ifndef SBN_GLSLANG
#error "the test target must define SBN_GLSLANG (the glslangValidator path)"
#endif

namespace sbn::test {

struct GlslCompile {
  std::string command;  // what ran, for failure messages
  int exit_code = -1;
  std::string log;              // glslangValidator's stdout and stderr
  std::vector<uint32_t> spirv;  // empty unless it succeeded
};

// Writes `source` to dir/t.comp and compiles it to dir/t.spv; `target` holds the target
// flags ("-V --target-env vulkan1.2" for Vulkan, "-G" for OpenGL).
inline GlslCompile compile_glsl(const std::filesystem::path& dir, const std::string& source,
                                const std::string& target = "-V --target-env vulkan1.2") {
  const std::filesystem::path comp = dir / "t.comp", spv = dir / "t.spv";
  std::filesystem::remove(spv);
  std::ofstream(comp, std::ios::binary) << source;
  GlslCompile r;
  r.command = std::string(SBN_GLSLANG) + " " + target + " -o " + spv.string() + " " + comp.string();
  FILE* p = popen((r.command + " 2>&1").c_str(), "r");
  if (!p) return r;
  char buf[4096];
  while (size_t got = fread(buf, 1, sizeof buf, p)) r.log.append(buf, got);
  int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (r.exit_code != 0) return r;
  std::ifstream in(spv, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  r.spirv.resize(bytes.size() / 4);
  std::memcpy(r.spirv.data(), bytes.data(), r.spirv.size() * 4);
  return r;
}

}  // namespace sbn::test
