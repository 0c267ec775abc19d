#pragma once
// VkInstance, with the Khronos validation layer and a debug-utils messenger when asked for.
#include <vulkan/vulkan.h>

#include <atomic>

#include "device/unique_handle.h"

namespace sbn {

class Instance {
 public:
  // validation: enable VK_LAYER_KHRONOS_validation; throws if the layer is missing.
  // Throws NoDeviceError if no Vulkan driver is installed.
  explicit Instance(bool validation);
  Instance(const Instance&) = delete;
  Instance& operator=(const Instance&) = delete;

  VkInstance handle() const { return instance_.get(); }
  // Validation messages of severity ERROR seen so far (each is also printed to stderr).
  int validation_errors() const { return errors_.load(); }
  // ERROR messages seen by every instance of this process, including destroyed ones.
  static int process_validation_errors();

 private:
  static VKAPI_ATTR VkBool32 VKAPI_CALL on_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                   VkDebugUtilsMessageTypeFlagsEXT types,
                                                   const VkDebugUtilsMessengerCallbackDataEXT* data, void* self);
  // Declared first, so it outlives the instance: destroying the instance is validated too.
  std::atomic<int> errors_{0};
  UniqueHandle<VkInstance> instance_;
  UniqueHandle<VkDebugUtilsMessengerEXT> messenger_;  // destroyed before the instance
};

}  // namespace sbn
