#pragma once
// VK_CHECK turns a failed Vulkan call into a VulkanError that names the call and the result.
#include <vulkan/vulkan.h>

#include <stdexcept>
#include <string>

namespace sbn {

const char* vk_result_name(VkResult result);

class VulkanError : public std::runtime_error {
 public:
  VulkanError(VkResult result, const std::string& what) : std::runtime_error(what), result(result) {}
  VkResult result;
};

// No usable Vulkan driver or device: tools print the message and exit with code 2.
class NoDeviceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

[[noreturn]] void throw_vk_error(VkResult result, const char* call, const char* file, int line);

// Fault injection, for tests only (like util/fault_point.h): nothing but a test calls
// set_vulkan_fault_hook. The hook sees each VK_CHECK call's text before it runs and returns
// VK_SUCCESS to run it, or a result the call then fails with without running.
using VulkanFaultHook = VkResult (*)(const char* call);
void set_vulkan_fault_hook(VulkanFaultHook hook);  // nullptr turns injection off
VkResult vulkan_fault_at(const char* call);        // VK_SUCCESS when no hook is set

}  // namespace sbn

#define VK_CHECK(call)                                                                                      \
  do {                                                                                                      \
    VkResult vk_check_result_ = ::sbn::vulkan_fault_at(#call);                                              \
    if (vk_check_result_ == VK_SUCCESS) vk_check_result_ = (call);                                          \
    if (vk_check_result_ != VK_SUCCESS) ::sbn::throw_vk_error(vk_check_result_, #call, __FILE__, __LINE__); \
  } while (0)
