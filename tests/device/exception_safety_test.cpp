// A wrapper whose constructor fails part-way must destroy what it had already created.
// Each test fails the k-th creating Vulkan call of one constructor (the fault hook of
// device/vk_check.h), for every k until the constructor runs through, then destroys the
// parent (the device, or the instance); the validation layer reports every object still
// alive at that point as an ERROR, which fails the test.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <functional>
#include <memory>
#include <string>

#include "device/buffer.h"
#include "device/commands.h"
#include "device/compute_pipeline.h"
#include "device/device.h"
#include "device/instance.h"
#include "device/timestamps.h"
#include "device/vk_check.h"
#include "sets/basic_sets.h"
#include "shaders/accel.spv.h"
#include "shaders/sim_interface.h"
#include "simulation/gpu_simulation.h"

namespace sbn::test {
namespace {

// The calls that create or set up an object (a constructor's steps); the others (submits,
// waits) are left alone, since failing a wait would leave work in flight.
bool creates(const char* call) {
  for (const char* prefix : {"vkCreate", "vkAllocate", "vkBind", "vkMap", "vkEnumerate"})
    if (std::strncmp(call, prefix, std::strlen(prefix)) == 0) return true;
  return false;
}

int g_fail_at = -1;  // index of the creating call to fail; -1: none
int g_calls = 0;
std::string g_failed;

VkResult fail_kth(const char* call) {
  if (!creates(call)) return VK_SUCCESS;
  if (g_calls++ != g_fail_at) return VK_SUCCESS;
  g_failed = call;
  return VK_ERROR_OUT_OF_HOST_MEMORY;
}

// Arms the hook for one attempt and disarms it however the attempt ends.
class FailKth {
 public:
  explicit FailKth(int k) {
    g_fail_at = k;
    g_calls = 0;
    g_failed.clear();
    set_vulkan_fault_hook(fail_kth);
  }
  ~FailKth() { set_vulkan_fault_hook(nullptr); }
  FailKth(const FailKth&) = delete;
  FailKth& operator=(const FailKth&) = delete;
};

class ExceptionSafety : public ::testing::Test {
 protected:
  // Own instance: the leak reports these tests provoke on purpose stay off other tests' counts.
  void SetUp() override { instance_ = std::make_unique<Instance>(true); }

  // Runs make(device) failing its k-th creating call, k = 0, 1, ..., on a fresh device each
  // time, and expects no validation error when that device is destroyed. Returns how many
  // creating calls make() has (the first k at which it ran through).
  int expect_no_leak_at_any_failure(const std::function<void(const Device&)>& make) {
    for (int k = 0; k < 1000; ++k) {
      auto device = std::make_unique<Device>(*instance_);
      bool threw = false;
      std::string failed;
      {
        FailKth arm(k);
        try {
          make(*device);
        } catch (const VulkanError& e) {
          threw = true;
          failed = g_failed;
          EXPECT_NE(std::string(e.what()).find(failed), std::string::npos) << e.what();
        }
      }
      const int before = instance_->validation_errors();
      device.reset();  // the layer reports every object the device still holds
      EXPECT_EQ(instance_->validation_errors(), before) << "left alive after failing call " << k << ": " << failed;
      if (!threw) return k;
    }
    ADD_FAILURE() << "never ran through";
    return 0;
  }

  std::unique_ptr<Instance> instance_;
};

// The probe itself: a handle created and not destroyed is reported when its device goes.
TEST_F(ExceptionSafety, TheLayerReportsAHandleLeftAlive) {
  auto device = std::make_unique<Device>(*instance_);
  VkFenceCreateInfo info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence fence = VK_NULL_HANDLE;
  ASSERT_EQ(vkCreateFence(device->handle(), &info, nullptr, &fence), VK_SUCCESS);
  const int before = instance_->validation_errors();
  std::fprintf(stderr, "(this test leaks a VkFence on purpose: one validation ERROR expected)\n");
  device.reset();
  EXPECT_GT(instance_->validation_errors(), before);
}

// And a device left alive is reported when its instance goes.
TEST_F(ExceptionSafety, TheLayerReportsADeviceLeftAlive) {
  auto instance = std::make_unique<Instance>(true);
  uint32_t count = 1;
  VkPhysicalDevice physical = VK_NULL_HANDLE;
  VkResult listed = vkEnumeratePhysicalDevices(instance->handle(), &count, &physical);
  ASSERT_TRUE(listed == VK_SUCCESS || listed == VK_INCOMPLETE);
  float priority = 1.0f;
  VkDeviceQueueCreateInfo qinfo{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  qinfo.queueCount = 1;
  qinfo.pQueuePriorities = &priority;
  VkDeviceCreateInfo dinfo{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  dinfo.queueCreateInfoCount = 1;
  dinfo.pQueueCreateInfos = &qinfo;
  VkDevice device = VK_NULL_HANDLE;
  ASSERT_EQ(vkCreateDevice(physical, &dinfo, nullptr, &device), VK_SUCCESS);
  const int before = Instance::process_validation_errors();
  std::fprintf(stderr, "(this test leaks a VkDevice on purpose: validation ERRORs expected)\n");
  instance.reset();
  EXPECT_GT(Instance::process_validation_errors(), before);
}

TEST_F(ExceptionSafety, Buffer) {
  EXPECT_EQ(expect_no_leak_at_any_failure([](const Device& d) { Buffer b(d, 1024); }), 4);
}

TEST_F(ExceptionSafety, Commands) {
  EXPECT_EQ(expect_no_leak_at_any_failure([](const Device& d) { Commands c(d); }), 2);
}

TEST_F(ExceptionSafety, Timestamps) {
  EXPECT_EQ(expect_no_leak_at_any_failure([](const Device& d) { Timestamps t(d, 2); }), 1);
}

// Six creating calls: module, set layout, pipeline layout, pipeline, pool, set.
TEST_F(ExceptionSafety, ComputePipeline) {
  namespace si = sim_interface;
  EXPECT_EQ(expect_no_leak_at_any_failure([](const Device& d) {
              ComputePipeline p(d, sbn_accel_spv, sizeof(sbn_accel_spv), si::BINDING_COUNT, sizeof(si::SimPush),
                                {{si::SPEC_LOCAL_SIZE, 8}, {si::SPEC_TARGETS, 4}});
            }),
            6);
}

// Five buffers (positions, velocities, accelerations, steps, partial sums), two pipelines,
// the commands and the timestamps, in one constructor.
TEST_F(ExceptionSafety, GpuSimulation) {
  const Points start = random_points(64, 1);
  const int calls = expect_no_leak_at_any_failure([&](const Device& d) { GpuSimulation sim(d, SimParams{}, start); });
  EXPECT_EQ(calls, 5 * 4 + 2 * 6 + 2 + 1);
}

// The device's own constructor: what it leaves alive is reported when the instance goes.
TEST_F(ExceptionSafety, Device) {
  int k = 0;
  for (;; ++k) {
    auto instance = std::make_unique<Instance>(true);
    bool threw = false;
    std::string failed;
    {
      FailKth arm(k);
      try {
        Device d(*instance);
      } catch (const VulkanError&) {
        threw = true;
        failed = g_failed;
      }
    }
    const int before = Instance::process_validation_errors();
    instance.reset();  // the layer reports a device still alive
    EXPECT_EQ(Instance::process_validation_errors(), before) << "left alive after failing call " << k << ": " << failed;
    if (!threw) break;
    ASSERT_LT(k, 100);
  }
  EXPECT_EQ(k, 4);  // two enumerations, the device, the command pool
}

}  // namespace
}  // namespace sbn::test
