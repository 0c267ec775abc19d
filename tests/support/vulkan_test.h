#pragma once
// Test fixture for anything that touches Vulkan: one validated instance and the default
// (lavapipe) device per test binary; a test fails if it caused any validation ERROR.
#include <gtest/gtest.h>

#include <memory>

#include "device/device.h"
#include "device/instance.h"

namespace sbn::test {

class VulkanTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (!instance_) {
      static_cast<void>(release_);  // a use, so the registration below is emitted
      instance_ = std::make_unique<Instance>(true);
      device_ = std::make_unique<Device>(*instance_);
    }
  }
  void SetUp() override { errors_before_ = instance_->validation_errors(); }
  void TearDown() override {
    EXPECT_EQ(instance_->validation_errors(), errors_before_) << "Vulkan validation errors during this test";
  }
  static const Device& device() { return *device_; }
  static const Instance& instance() { return *instance_; }

 private:
  // Destroys the device and instance when all tests are done, inside RUN_ALL_TESTS. Left to
  // static destruction at exit() they would go after the validation layer's own statics
  // (the loader loads the layer later than these were constructed, so its destructors run
  // first), and vkDestroyDevice crashed inside the layer (SIGSEGV after PASSED, Vulkan
  // layers 1.4.309 on Debian 13).
  struct Release : ::testing::Environment {
    void TearDown() override {
      device_.reset();
      instance_.reset();
    }
  };
  static inline std::unique_ptr<Instance> instance_;
  static inline std::unique_ptr<Device> device_;
  static inline ::testing::Environment* const release_ = ::testing::AddGlobalTestEnvironment(new Release);
  int errors_before_ = 0;
};

}  // namespace sbn::test
