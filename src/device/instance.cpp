#include "device/instance.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include <unistd.h>

#include "device/vk_check.h"

namespace sbn {

namespace {
constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";
std::atomic<int> g_process_errors{0};

bool layer_present(const char* name) {
  uint32_t count = 0;
  vkEnumerateInstanceLayerProperties(&count, nullptr);
  std::vector<VkLayerProperties> layers(count);
  vkEnumerateInstanceLayerProperties(&count, layers.data());
  for (const auto& l : layers)
    if (std::strcmp(l.layerName, name) == 0) return true;
  return false;
}
}  // namespace

Instance::Instance(bool validation) : instance_([](VkInstance i) { vkDestroyInstance(i, nullptr); }) {
  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "sbn";
  app.apiVersion = VK_API_VERSION_1_2;

  VkDebugUtilsMessengerCreateInfoEXT messenger_info{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  messenger_info.messageSeverity =
      VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  messenger_info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                               VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                               VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  messenger_info.pfnUserCallback = &Instance::on_message;
  messenger_info.pUserData = this;

  std::vector<const char*> layers, extensions;
  if (validation) {
    if (!layer_present(kValidationLayer))
      throw NoDeviceError(
          "validation requested but VK_LAYER_KHRONOS_validation is missing: "
          "install the package vulkan-validationlayers");
    layers.push_back(kValidationLayer);
    extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  }

  VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  info.pApplicationInfo = &app;
  info.enabledLayerCount = uint32_t(layers.size());
  info.ppEnabledLayerNames = layers.data();
  info.enabledExtensionCount = uint32_t(extensions.size());
  info.ppEnabledExtensionNames = extensions.data();
  // Chained so that instance creation and destruction are validated too.
  if (validation) info.pNext = &messenger_info;

  VkResult r = vkCreateInstance(&info, nullptr, instance_.out());
  // An unparsable driver manifest (JSON) named by VK_DRIVER_FILES comes back as
  // VK_ERROR_OUT_OF_HOST_MEMORY from loader 1.3.239 (Debian 12) and as
  // VK_ERROR_INCOMPATIBLE_DRIVER from 1.4.309 (Debian 13): name the variable the user set.
  // (A variable naming only missing files is the plain "no driver" case.)
  std::string driver_files;
  for (const char* var : {"VK_DRIVER_FILES", "VK_ICD_FILENAMES"}) {
    const char* v = std::getenv(var);
    if (!v || !*v || !driver_files.empty()) continue;
    std::string list = v;
    bool any_exists = false;
    for (size_t at = 0; at <= list.size();) {
      size_t end = std::min(list.find(':', at), list.size());
      any_exists = any_exists || (end > at && access(list.substr(at, end - at).c_str(), F_OK) == 0);
      at = end + 1;
    }
    if (any_exists) driver_files = std::string(var) + "=" + v + ": check that it names a valid driver manifest (JSON)";
  }
  if ((r == VK_ERROR_INCOMPATIBLE_DRIVER || r == VK_ERROR_INITIALIZATION_FAILED) && driver_files.empty())
    throw NoDeviceError(std::string("no Vulkan driver found (vkCreateInstance: ") + vk_result_name(r) +
                        "): install the package mesa-vulkan-drivers for the lavapipe CPU device");
  if (r != VK_SUCCESS) {
    std::string hint =
        driver_files.empty() ? "check the Vulkan driver installation (mesa-vulkan-drivers for lavapipe)" : driver_files;
    throw NoDeviceError(std::string("cannot create a Vulkan instance (vkCreateInstance: ") + vk_result_name(r) + "); " +
                        hint);
  }

  if (validation) {
    VkInstance inst = instance_.get();
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(inst, "vkCreateDebugUtilsMessengerEXT"));
    auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(inst, "vkDestroyDebugUtilsMessengerEXT"));
    messenger_ = UniqueHandle<VkDebugUtilsMessengerEXT>(
        [inst, destroy](VkDebugUtilsMessengerEXT m) { destroy(inst, m, nullptr); });
    VK_CHECK(create(inst, &messenger_info, nullptr, messenger_.out()));
  }
}

VkBool32 Instance::on_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity, VkDebugUtilsMessageTypeFlagsEXT types,
                              const VkDebugUtilsMessengerCallbackDataEXT* data, void* self) {
  // Only the validation layer's findings count; the loader's general messages (drivers
  // skipped or missing) are reported by the error the failing call throws.
  if (!(types & VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT)) return VK_FALSE;
  bool error = severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  if (error) {
    static_cast<Instance*>(self)->errors_++;
    g_process_errors++;
  }
  std::fprintf(stderr, "vulkan %s: %s\n", error ? "ERROR" : "warning", data->pMessage);
  return VK_FALSE;
}

}  // namespace sbn

namespace sbn {
int Instance::process_validation_errors() { return g_process_errors.load(); }
}  // namespace sbn
