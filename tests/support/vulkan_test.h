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
  static inline std::unique_ptr<Instance> instance_;
  static inline std::unique_ptr<Device> device_;
  int errors_before_ = 0;
};

}  // namespace sbn::test
