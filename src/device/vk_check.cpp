#include "device/vk_check.h"

#include <atomic>
#include <utility>

namespace sbn {

namespace {
std::atomic<VulkanFaultHook> g_fault_hook{nullptr};
}

void set_vulkan_fault_hook(VulkanFaultHook hook) { g_fault_hook.store(hook); }

VkResult vulkan_fault_at(const char* call) {
  VulkanFaultHook hook = g_fault_hook.load();
  return hook ? hook(call) : VK_SUCCESS;
}

const char* vk_result_name(VkResult result) {
  // A table, not a switch: VkResult is open (every header adds codes), so the unlisted ones
  // need a fallback that -Wswitch-enum would not allow in a switch.
  static constexpr std::pair<VkResult, const char*> kNames[] = {
      {VK_SUCCESS, "VK_SUCCESS"},
      {VK_NOT_READY, "VK_NOT_READY"},
      {VK_TIMEOUT, "VK_TIMEOUT"},
      {VK_INCOMPLETE, "VK_INCOMPLETE"},
      {VK_ERROR_OUT_OF_HOST_MEMORY, "VK_ERROR_OUT_OF_HOST_MEMORY"},
      {VK_ERROR_OUT_OF_DEVICE_MEMORY, "VK_ERROR_OUT_OF_DEVICE_MEMORY"},
      {VK_ERROR_INITIALIZATION_FAILED, "VK_ERROR_INITIALIZATION_FAILED"},
      {VK_ERROR_DEVICE_LOST, "VK_ERROR_DEVICE_LOST"},
      {VK_ERROR_MEMORY_MAP_FAILED, "VK_ERROR_MEMORY_MAP_FAILED"},
      {VK_ERROR_LAYER_NOT_PRESENT, "VK_ERROR_LAYER_NOT_PRESENT"},
      {VK_ERROR_EXTENSION_NOT_PRESENT, "VK_ERROR_EXTENSION_NOT_PRESENT"},
      {VK_ERROR_FEATURE_NOT_PRESENT, "VK_ERROR_FEATURE_NOT_PRESENT"},
      {VK_ERROR_INCOMPATIBLE_DRIVER, "VK_ERROR_INCOMPATIBLE_DRIVER"},
      {VK_ERROR_TOO_MANY_OBJECTS, "VK_ERROR_TOO_MANY_OBJECTS"},
      {VK_ERROR_FORMAT_NOT_SUPPORTED, "VK_ERROR_FORMAT_NOT_SUPPORTED"},
      {VK_ERROR_FRAGMENTED_POOL, "VK_ERROR_FRAGMENTED_POOL"},
      {VK_ERROR_UNKNOWN, "VK_ERROR_UNKNOWN"},
      {VK_ERROR_OUT_OF_POOL_MEMORY, "VK_ERROR_OUT_OF_POOL_MEMORY"},
      {VK_ERROR_INVALID_EXTERNAL_HANDLE, "VK_ERROR_INVALID_EXTERNAL_HANDLE"},
  };
  for (const auto& [code, name] : kNames)
    if (code == result) return name;
  return "VK_ERROR_(unlisted)";
}

void throw_vk_error(VkResult result, const char* call, const char* file, int line) {
  throw VulkanError(result, std::string(call) + " failed with " + vk_result_name(result) + " (" +
                                std::to_string(int(result)) + ") at " + file + ":" + std::to_string(line));
}

}  // namespace sbn
