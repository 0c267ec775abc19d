#pragma once
// A storage buffer in host-visible memory, mapped for its whole life.
#include <vulkan/vulkan.h>

#include <cstddef>

#include "device/device.h"
#include "device/unique_handle.h"

namespace sbn {

class Buffer {
 public:
  Buffer(const Device& device, VkDeviceSize size);
  Buffer(const Buffer&) = delete;
  Buffer& operator=(const Buffer&) = delete;

  VkBuffer handle() const { return buffer_.get(); }
  VkDeviceSize size() const { return size_; }
  void* data() const { return mapped_; }
  template <class T>
  T* as() const {
    return static_cast<T*>(mapped_);
  }

 private:
  // Declared before the buffer, so the buffer is destroyed first.
  UniqueHandle<VkDeviceMemory> memory_;
  UniqueHandle<VkBuffer> buffer_;
  VkDeviceSize size_;
  void* mapped_ = nullptr;
};

}  // namespace sbn
