#pragma once
// Physical device choice, logical device, its compute queue and a command pool.
#include <vulkan/vulkan.h>

#include <string>
#include <vector>

#include "device/instance.h"
#include "device/unique_handle.h"

namespace sbn {

struct DeviceInfo {
  uint32_t index;
  std::string name;
  VkPhysicalDeviceType type;
  VkDriverId driver;
};

std::vector<DeviceInfo> list_devices(const Instance& instance);
// One line per device: "index: name (type, driver)".
std::string describe_devices(const Instance& instance);

class Device {
 public:
  // selector: "" picks lavapipe when present, else the first discrete GPU, else device 0;
  // a number picks that index; any other text picks the first device whose name contains it
  // (case-insensitive). Throws NoDeviceError when nothing matches.
  Device(const Instance& instance, const std::string& selector = "");
  Device(const Device&) = delete;
  Device& operator=(const Device&) = delete;

  VkDevice handle() const { return device_.get(); }
  VkQueue queue() const { return queue_; }
  VkCommandPool command_pool() const { return pool_.get(); }
  const VkPhysicalDeviceProperties& properties() const { return props_; }
  const std::string& name() const { return name_; }
  bool is_lavapipe() const { return driver_ == VK_DRIVER_ID_MESA_LLVMPIPE; }
  // Memory type for buffers the host maps: device-local if possible, always host-visible+coherent.
  uint32_t mappable_memory_type(uint32_t allowed_types) const;

 private:
  UniqueHandle<VkDevice> device_;
  UniqueHandle<VkCommandPool> pool_;  // destroyed before the device
  VkQueue queue_ = VK_NULL_HANDLE;
  VkPhysicalDeviceProperties props_{};
  VkPhysicalDeviceMemoryProperties memory_{};
  VkDriverId driver_{};
  std::string name_;
};

}  // namespace sbn
