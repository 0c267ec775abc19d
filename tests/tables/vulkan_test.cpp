// A shader that #includes a generated header reads back exactly the .bin's floats on the
// device, through the const-array path and through the storage-buffer path.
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
         (buffer_path ? "#define SBN_CONST_ARRAY_MAX_N 0\n" : "") +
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

std::vector<uint32_t> compile(const ScratchDir& dir, const std::string& source) {
  GlslCompile c = compile_glsl(dir.path(), source, "-V --target-env vulkan1.2 --quiet");
  if (c.exit_code != 0) ADD_FAILURE() << c.command << "\n" << c.log;
  return c.spirv;
}

class TableShader : public VulkanTest {
 protected:
  // Runs the shader for a baked N = 64 table; returns the floats it wrote and the .bin's.
  void run(Encoding encoding, bool buffer_path, std::vector<float>* got, std::vector<float>* want) {
    auto dir = scratch_dir();
    write_table_set(dir.string(), {{fibonacci_table(kN, encoding)}},
                    {"sbn-bake --test", "sbn-bake test", "spherical blue noise"});
    TableLoad load = load_table((dir / "sbn_0064.bin").string());
    ASSERT_TRUE(load.ok()) << load.message;
    std::vector<uint32_t> spirv = compile(dir, shader(buffer_path));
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

  void expect_bit_exact(Encoding encoding, bool buffer_path) {
    std::vector<float> got, want;
    run(encoding, buffer_path, &got, &want);
    ASSERT_EQ(got.size(), want.size());
    for (size_t i = 0; i < want.size(); ++i) ASSERT_EQ(bits(got[i]), bits(want[i])) << "float " << i;
  }
};

TEST_F(TableShader, ConstArrayPathMatchesBinBitForBit) { expect_bit_exact(Encoding::Float32, false); }
TEST_F(TableShader, StorageBufferPathMatchesBinBitForBit) { expect_bit_exact(Encoding::Float32, true); }
TEST_F(TableShader, Oct32ConstArrayPathMatchesBinBitForBit) { expect_bit_exact(Encoding::Oct32, false); }

// The shader decodes oct32 in float, the loader in double: equal up to float rounding.
TEST_F(TableShader, Oct32StorageBufferPathMatchesBinWithinRounding) {
  std::vector<float> got, want;
  run(Encoding::Oct32, true, &got, &want);
  ASSERT_EQ(got.size(), want.size());
  for (size_t i = 0; i < want.size(); ++i) ASSERT_NEAR(got[i], want[i], 4e-7) << "float " << i;
}

}  // namespace
}  // namespace sbn::test
