#pragma once
// A storage buffer in host-visible memory, mapped for its whole life.
#include <vulkan/vulkan.h>

#include <cstddef>

#include "device/device.h"

namespace sbn {

class Buffer {
 public:
  Buffer(const Device& device, VkDeviceSize size);
  ~Buffer();
  Buffer(const Buffer&) = delete;
  Buffer& operator=(const Buffer&) = delete;

  VkBuffer handle() const { return buffer_; }
  VkDeviceSize size() const { return size_; }
  void* data() const { return mapped_; }
  template <class T> T* as() const { return static_cast<T*>(mapped_); }

 private:
  const Device& device_;
  VkBuffer buffer_ = VK_NULL_HANDLE;
  VkDeviceMemory memory_ = VK_NULL_HANDLE;
  VkDeviceSize size_;
  void* mapped_ = nullptr;
};

}  // namespace sbn
