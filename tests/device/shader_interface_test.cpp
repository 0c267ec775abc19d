// The host side of the host-shader contract: the host's push block has the offsets the
// simulation shaders read; specialization constants reach the ids they name, whatever their
// order in the list; a list naming an id twice is refused; and the simulation refuses more
// particles per invocation than accel.comp's arrays hold.
#include <gtest/gtest.h>

#include <cstddef>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "device/buffer.h"
#include "device/commands.h"
#include "device/compute_pipeline.h"
#include "shaders/accel.spv.h"
#include "shaders/move.spv.h"
#include "shaders/sim_interface.h"
#include "simulation/gpu_simulation.h"
#include "support/glsl_compile.h"
#include "support/push_block_offsets.h"
#include "support/scratch_dir.h"
#include "support/vulkan_test.h"

namespace sbn::test {
namespace {

// Writes its three constants, declared with ids 7, 2 and 5, to out[0..2].
constexpr const char* kShader =
    "#version 450\n"
    "layout(local_size_x = 1) in;\n"
    "layout(constant_id = 7) const uint A = 1u;\n"
    "layout(constant_id = 2) const uint B = 2u;\n"
    "layout(constant_id = 5) const uint C = 3u;\n"
    "layout(std430, binding = 0) writeonly buffer Out { uint o[]; };\n"
    "void main() { o[0] = A; o[1] = B; o[2] = C; }\n";

std::vector<uint32_t> compile(const std::string& source) {
  ScratchDir dir("sbn-shader-interface");
  GlslCompile c = compile_glsl(dir.path(), source, "-V --target-env vulkan1.2 --quiet");
  if (c.exit_code != 0 || c.spirv.empty()) throw std::runtime_error("glslang failed: " + c.command + "\n" + c.log);
  return c.spirv;
}

TEST(SimPush, HasTheOffsetsTheShadersRead) {
  using P = sim_interface::SimPush;
  const std::vector<uint32_t> host = {offsetof(P, n),        offsetof(P, slot),      offsetof(P, mode),
                                      offsetof(P, dt),       offsetof(P, max_step),  offsetof(P, damping),
                                      offsetof(P, qs2),      offsetof(P, tolerance), offsetof(P, accel_cap),
                                      offsetof(P, antipode), offsetof(P, j_begin),   offsetof(P, j_end)};
  EXPECT_EQ(push_block_offsets(sbn_accel_spv, sizeof(sbn_accel_spv)), host);
  EXPECT_EQ(push_block_offsets(sbn_move_spv, sizeof(sbn_move_spv)), host);
}

class SpecConstants : public VulkanTest {
 protected:
  std::vector<uint32_t> run(const std::vector<SpecConstant>& spec) {
    static const std::vector<uint32_t> spirv = compile(kShader);
    Buffer out(device(), 3 * sizeof(uint32_t));
    ComputePipeline pipeline(device(), spirv.data(), spirv.size() * 4, 1, 0, spec);
    pipeline.bind({{0, &out}});
    Commands cmd(device());
    cmd.begin();
    cmd.dispatch(pipeline, 1, nullptr);
    cmd.submit_and_wait();
    return std::vector<uint32_t>(out.as<uint32_t>(), out.as<uint32_t>() + 3);
  }
};

TEST_F(SpecConstants, ReachTheirIdsInAnyOrder) {
  EXPECT_EQ(run({}), (std::vector<uint32_t>{1, 2, 3}));  // the shader's defaults
  EXPECT_EQ(run({{5, 30}, {7, 10}}), (std::vector<uint32_t>{10, 2, 30}));
  EXPECT_EQ(run({{7, 10}, {5, 30}, {2, 20}}), (std::vector<uint32_t>{10, 20, 30}));
}

TEST_F(SpecConstants, AnIdGivenTwiceIsRefused) {
  try {
    run({{5, 30}, {2, 20}, {5, 31}});
    FAIL() << "no error";
  } catch (const std::logic_error& e) {
    EXPECT_STREQ(e.what(), "ComputePipeline: specialization constant id 5 given twice");
  }
}

// Buffers are bound by their BINDING_* key: a list that misses a binding, names one twice or
// names one the layout lacks is refused, before any descriptor is written.
TEST_F(SpecConstants, BindingsAreKeyedAndComplete) {
  const std::vector<uint32_t> spirv = compile(kShader);
  Buffer a(device(), 16), b(device(), 16);
  ComputePipeline two(device(), spirv.data(), spirv.size() * 4, 2, 0, {});
  EXPECT_THROW(two.bind({{0, &a}}), std::logic_error);           // binding 1 missing
  EXPECT_THROW(two.bind({{0, &a}, {0, &b}}), std::logic_error);  // 0 twice
  EXPECT_THROW(two.bind({{0, &a}, {2, &b}}), std::logic_error);  // no binding 2
  EXPECT_THROW(two.bind({{0, &a}, {1, nullptr}}), std::logic_error);
  EXPECT_NO_THROW(two.bind({{1, &b}, {0, &a}}));  // any order
}

TEST(Targets, AboveTheShadersArraysIsRefused) {
  EXPECT_EQ(checked_targets(1), 1u);
  EXPECT_EQ(checked_targets(sim_interface::MAX_TARGETS), sim_interface::MAX_TARGETS);
  for (uint32_t bad : {0u, sim_interface::MAX_TARGETS + 1}) {
    try {
      checked_targets(bad);
      FAIL() << bad << " accepted";
    } catch (const std::logic_error& e) {
      EXPECT_EQ(std::string(e.what()),
                "accel.comp computes 1..16 particles per invocation (MAX_TARGETS in shaders/sim_interface.h), not " +
                    std::to_string(bad));
    }
  }
}

}  // namespace
}  // namespace sbn::test
