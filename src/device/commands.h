#pragma once
// One primary command buffer and the fence that waits for it.
#include <vulkan/vulkan.h>

#include <cstdint>

#include "device/compute_pipeline.h"
#include "device/device.h"
#include "device/unique_handle.h"

namespace sbn {

class Commands {
 public:
  explicit Commands(const Device& device);
  Commands(const Commands&) = delete;
  Commands& operator=(const Commands&) = delete;

  VkCommandBuffer begin();
  void dispatch(const ComputePipeline& pipeline, uint32_t groups, const void* push_constants);
  // Makes all earlier shader and transfer writes visible to later shader reads/writes.
  void barrier();
  // Fills `bytes` bytes from `offset` with the 32-bit word `value`.
  void fill(const Buffer& buffer, VkDeviceSize offset, VkDeviceSize bytes, uint32_t value);
  void submit_and_wait();

 private:
  const Device& device_;
  UniqueHandle<VkCommandBuffer> cmd_;
  UniqueHandle<VkFence> fence_;
};

}  // namespace sbn
