// A shader that #includes a generated header reads back exactly the .bin's floats on the
// device, through the const-array path and through the storage-buffer path; the same for
// the HLSL form (glslang's HLSL front end) and the WGSL form (naga), each compiled to SPIR-V.
#include <gtest/gtest.h>

#include <cstring>

#include "device/buffer.h"
#include "device/commands.h"
#include "device/compute_pipeline.h"
#include "support/vulkan_test.h"
#include "table_fixtures.h"
#include "tables/manifest.h"

namespace sbn::test {
namespace {

constexpr uint32_t kN = 64;

// Copies point i to out[3i..3i+2]; the table buffer (binding 1) exists only on the buffer path.
std::string shader(bool buffer_path) {
  return std::string("#version 450\n#extension GL_GOOGLE_include_directive : require\n") +
         (buffer_path ? "#define SBN_CONST_ARRAY_MAX_N 0\n" : "#define SBN_CONST_ARRAY_MAX_N 64\n") +
         "#include \"sbn_0064.h\"\n"
         "layout(local_size_x = 8) in;\n"
         "layout(std430, binding = 0) writeonly buffer Out { float o[]; };\n" +
         (buffer_path ? "layout(std430, binding = 1) SBN_0064_BUFFER;\n" : "") +
         "void main() {\n"
         "  uint i = gl_GlobalInvocationID.x;\n"
         "  if (i >= uint(SBN_0064_N)) return;\n"
         "  vec3 p = SBN_0064_POINT(i);\n"
         "  o[3u * i] = p.x; o[3u * i + 1u] = p.y; o[3u * i + 2u] = p.z;\n"
         "}\n";
}

// The same in HLSL: the table buffer (ByteAddressBuffer) at binding 1 on the buffer path.
std::string hlsl_shader(bool buffer_path) {
  return std::string(buffer_path ? "#define SBN_CONST_ARRAY_MAX_N 0\n" : "#define SBN_CONST_ARRAY_MAX_N 64\n") +
         "#include \"sbn_0064.hlsl\"\n"
         "[[vk::binding(0, 0)]] RWStructuredBuffer<float> o;\n" +
         (buffer_path ? "[[vk::binding(1, 0)]] SBN_0064_BUFFER;\n" : "") +
         "[numthreads(8, 1, 1)]\n"
         "void main(uint3 id : SV_DispatchThreadID) {\n"
         "  uint i = id.x;\n"
         "  if (i >= SBN_0064_N) return;\n"
         "  float3 p = SBN_0064_POINT(i);\n"
         "  o[3u * i] = p.x; o[3u * i + 1u] = p.y; o[3u * i + 2u] = p.z;\n"
         "}\n";
}

// WGSL has no #include: the table file goes first, then the shader.
std::string wgsl_shader(const ScratchDir& dir) {
  return read_text(dir / "sbn_0064.wgsl") +
         "@group(0) @binding(0) var<storage, read_write> o: array<f32>;\n"
         "@compute @workgroup_size(8)\n"
         "fn main(@builtin(global_invocation_id) id: vec3<u32>) {\n"
         "  let i = id.x;\n"
         "  if (i >= SBN_0064_N) { return; }\n"
         "  let p = sbn_0064_point(i);\n"
         "  o[3u * i] = p.x; o[3u * i + 1u] = p.y; o[3u * i + 2u] = p.z;\n"
         "}\n";
}

enum class Language { Glsl, Hlsl, Wgsl };

std::vector<uint32_t> compile(const ScratchDir& dir, const std::string& source, Language language = Language::Glsl) {
  const char* file = language == Language::Glsl ? "t.comp" : language == Language::Hlsl ? "t.hlsl" : "t.wgsl";
  write_text(dir / file, source);
  std::string out, cmd;
  if (language == Language::Wgsl)
    cmd = std::string(SBN_NAGA) + " " + (dir / file).string() + " " + (dir / "t.spv").string();
  else  // HLSL: SPIR-V 1.3, since glslang's HLSL path still decorates buffers BufferBlock
    cmd = std::string(SBN_GLSLANG) + (language == Language::Hlsl ? " -D -S comp -e main" : "") + " -V --target-env " +
          std::string(language == Language::Hlsl ? "vulkan1.1" : "vulkan1.2") + " --quiet -I" + dir.string() + " -o " +
          (dir / "t.spv").string() + " " + (dir / file).string();
  if (run_command(cmd, &out) != 0) ADD_FAILURE() << cmd << "\n" << out;
  std::string spv = read_text(dir / "t.spv");
  std::vector<uint32_t> words(spv.size() / 4);
  std::memcpy(words.data(), spv.data(), words.size() * 4);
  return words;
}

class TableShader : public VulkanTest {
 protected:
  // Runs the shader for a baked N = 64 table; returns the floats it wrote and the .bin's.
  void run(Encoding encoding, bool buffer_path, std::vector<float>* got, std::vector<float>* want,
           Language language = Language::Glsl) {
    auto dir = scratch_dir();
    write_table_set(dir.string(), {{fibonacci_table(kN, encoding)}},
                    {"sbn-bake --test", "sbn-bake test", "spherical blue noise"});
    TableLoad load = load_table((dir / "sbn_0064.bin").string());
    ASSERT_TRUE(load.ok()) << load.message;
    std::vector<uint32_t> spirv = compile(dir,
                                          language == Language::Glsl   ? shader(buffer_path)
                                          : language == Language::Hlsl ? hlsl_shader(buffer_path)
                                                                       : wgsl_shader(dir),
                                          language);
    ASSERT_FALSE(spirv.empty());

    Buffer out(device(), kN * 3 * sizeof(float));
    std::memset(out.data(), 0xff, out.size());  // NaN: a point the shader skipped cannot match
    Buffer table(device(), load.table.payload.size());
    std::memcpy(table.data(), load.table.payload.data(), load.table.payload.size());
    ComputePipeline pipeline(device(), spirv.data(), spirv.size() * 4, buffer_path ? 2 : 1, 0, {});
    if (buffer_path)
      pipeline.bind({{0, &out}, {1, &table}});
    else
      pipeline.bind({{0, &out}});
    Commands cmd(device());
    cmd.begin();
    cmd.dispatch(pipeline, kN / 8, nullptr);
    cmd.submit_and_wait();
    got->assign(out.as<float>(), out.as<float>() + kN * 3);
    *want = load.table.xyz;
  }

  void expect_bit_exact(Encoding encoding, bool buffer_path, Language language = Language::Glsl) {
    std::vector<float> got, want;
    run(encoding, buffer_path, &got, &want, language);
    ASSERT_EQ(got.size(), want.size());
    for (size_t i = 0; i < want.size(); ++i) ASSERT_EQ(bits(got[i]), bits(want[i])) << "float " << i;
  }
};

TEST_F(TableShader, ConstArrayPathMatchesBinBitForBit) { expect_bit_exact(Encoding::Float32, false); }
TEST_F(TableShader, StorageBufferPathMatchesBinBitForBit) { expect_bit_exact(Encoding::Float32, true); }
TEST_F(TableShader, Oct32ConstArrayPathMatchesBinBitForBit) { expect_bit_exact(Encoding::Oct32, false); }

TEST_F(TableShader, HlslConstArrayPathMatchesBinBitForBit) {
  expect_bit_exact(Encoding::Float32, false, Language::Hlsl);
}
TEST_F(TableShader, HlslBufferPathMatchesBinBitForBit) { expect_bit_exact(Encoding::Float32, true, Language::Hlsl); }
TEST_F(TableShader, HlslOct32ConstArrayPathMatchesBinBitForBit) {
  expect_bit_exact(Encoding::Oct32, false, Language::Hlsl);
}
TEST_F(TableShader, HlslOct32BufferPathMatchesBinWithinRounding) {
  std::vector<float> got, want;
  run(Encoding::Oct32, true, &got, &want, Language::Hlsl);
  ASSERT_EQ(got.size(), want.size());
  for (size_t i = 0; i < want.size(); ++i) ASSERT_NEAR(got[i], want[i], 4e-7) << "float " << i;
}
TEST_F(TableShader, WgslMatchesBinBitForBit) { expect_bit_exact(Encoding::Float32, false, Language::Wgsl); }
TEST_F(TableShader, WgslOct32MatchesBinBitForBit) { expect_bit_exact(Encoding::Oct32, false, Language::Wgsl); }

// The shader decodes oct32 in float, the loader in double: equal up to float rounding.
TEST_F(TableShader, Oct32StorageBufferPathMatchesBinWithinRounding) {
  std::vector<float> got, want;
  run(Encoding::Oct32, true, &got, &want);
  ASSERT_EQ(got.size(), want.size());
  for (size_t i = 0; i < want.size(); ++i) ASSERT_NEAR(got[i], want[i], 4e-7) << "float " << i;
}

}  // namespace
}  // namespace sbn::test
