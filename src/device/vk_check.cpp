#include "device/vk_check.h"

#include <atomic>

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
  switch (result) {
#define SBN_NAME(r) \
  case r: return #r;
    SBN_NAME(VK_SUCCESS)
    SBN_NAME(VK_NOT_READY)
    SBN_NAME(VK_TIMEOUT)
    SBN_NAME(VK_INCOMPLETE)
    SBN_NAME(VK_ERROR_OUT_OF_HOST_MEMORY)
    SBN_NAME(VK_ERROR_OUT_OF_DEVICE_MEMORY)
    SBN_NAME(VK_ERROR_INITIALIZATION_FAILED)
    SBN_NAME(VK_ERROR_DEVICE_LOST)
    SBN_NAME(VK_ERROR_MEMORY_MAP_FAILED)
    SBN_NAME(VK_ERROR_LAYER_NOT_PRESENT)
    SBN_NAME(VK_ERROR_EXTENSION_NOT_PRESENT)
    SBN_NAME(VK_ERROR_FEATURE_NOT_PRESENT)
    SBN_NAME(VK_ERROR_INCOMPATIBLE_DRIVER)
    SBN_NAME(VK_ERROR_TOO_MANY_OBJECTS)
    SBN_NAME(VK_ERROR_FORMAT_NOT_SUPPORTED)
    SBN_NAME(VK_ERROR_FRAGMENTED_POOL)
    SBN_NAME(VK_ERROR_UNKNOWN)
    SBN_NAME(VK_ERROR_OUT_OF_POOL_MEMORY)
    SBN_NAME(VK_ERROR_INVALID_EXTERNAL_HANDLE)
#undef SBN_NAME
    default: return "VK_ERROR_(unlisted)";
  }
}

void throw_vk_error(VkResult result, const char* call, const char* file, int line) {
  throw VulkanError(result, std::string(call) + " failed with " + vk_result_name(result) + " (" +
                                std::to_string(int(result)) + ") at " + file + ":" + std::to_string(line));
}

}  // namespace sbn
