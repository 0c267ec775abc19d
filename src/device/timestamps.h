#pragma once
// A pool of timestamp queries, read back in seconds.
#include <vulkan/vulkan.h>

#include "device/device.h"
#include "device/unique_handle.h"

namespace sbn {

class Timestamps {
 public:
  Timestamps(const Device& device, uint32_t count);
  Timestamps(const Timestamps&) = delete;
  Timestamps& operator=(const Timestamps&) = delete;

  void reset(VkCommandBuffer cmd);
  void write(VkCommandBuffer cmd, uint32_t index);
  // Seconds between queries `from` and `to` (both must have been written and completed).
  double seconds_between(uint32_t from, uint32_t to) const;

 private:
  const Device& device_;
  UniqueHandle<VkQueryPool> pool_;
  uint32_t count_;
  double period_ns_;
};

}  // namespace sbn
