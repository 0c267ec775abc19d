#include "device/device.h"

#include <algorithm>
#include <cctype>
#include <utility>

#include "device/vk_check.h"

namespace sbn {

namespace {

std::vector<VkPhysicalDevice> physical_devices(const Instance& instance) {
  uint32_t count = 0;
  VK_CHECK(vkEnumeratePhysicalDevices(instance.handle(), &count, nullptr));
  std::vector<VkPhysicalDevice> devices(count);
  VK_CHECK(vkEnumeratePhysicalDevices(instance.handle(), &count, devices.data()));
  return devices;
}

DeviceInfo info_of(VkPhysicalDevice d, uint32_t index) {
  VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
  VkPhysicalDeviceProperties2 props{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
  props.pNext = &driver;
  vkGetPhysicalDeviceProperties2(d, &props);
  return {index, props.properties.deviceName, props.properties.deviceType, driver.driverID};
}

std::vector<DeviceInfo> infos_of(const std::vector<VkPhysicalDevice>& devices) {
  std::vector<DeviceInfo> out;
  for (uint32_t i = 0; i < devices.size(); ++i) out.push_back(info_of(devices[i], i));
  return out;
}

// A table, not a switch: Vulkan's enums are open, and any type not listed is "other".
const char* type_name(VkPhysicalDeviceType t) {
  static constexpr std::pair<VkPhysicalDeviceType, const char*> kNames[] = {
      {VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU, "integrated GPU"},
      {VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU, "discrete GPU"},
      {VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU, "virtual GPU"},
      {VK_PHYSICAL_DEVICE_TYPE_CPU, "CPU"},
  };
  for (const auto& [type, name] : kNames)
    if (type == t) return name;
  return "other";
}

std::string lower(std::string s) {
  for (auto& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

const char* kNoDevice = "no Vulkan device found: install the package mesa-vulkan-drivers for the lavapipe CPU device";

}  // namespace

std::vector<DeviceInfo> list_devices(const Instance& instance) { return infos_of(physical_devices(instance)); }

std::string describe_devices(const Instance& instance) {
  std::string s;
  for (const auto& d : list_devices(instance))
    s += std::to_string(d.index) + ": " + d.name + " (" + type_name(d.type) +
         (d.driver == VK_DRIVER_ID_MESA_LLVMPIPE ? ", lavapipe" : "") + ")\n";
  return s;
}

Device::Device(const Instance& instance, const std::string& selector)
    : device_([](VkDevice d) { vkDestroyDevice(d, nullptr); }) {
  auto devices = physical_devices(instance);
  if (devices.empty()) throw NoDeviceError(kNoDevice);
  const std::vector<DeviceInfo> infos = infos_of(devices);

  int chosen = -1;
  if (selector.empty()) {
    for (const auto& d : infos)
      if (d.driver == VK_DRIVER_ID_MESA_LLVMPIPE) {
        chosen = int(d.index);
        break;
      }
    if (chosen < 0)
      for (const auto& d : infos)
        if (d.type == VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU) {
          chosen = int(d.index);
          break;
        }
    if (chosen < 0) chosen = 0;
  } else if (std::all_of(selector.begin(), selector.end(), ::isdigit)) {
    unsigned long idx = std::stoul(selector);
    if (idx >= infos.size())
      throw NoDeviceError("no Vulkan device with index " + selector + "; there are " + std::to_string(infos.size()) +
                          " (see --list-devices)");
    chosen = int(idx);
  } else {
    for (const auto& d : infos)
      if (lower(d.name).find(lower(selector)) != std::string::npos) {
        chosen = int(d.index);
        break;
      }
    if (chosen < 0) throw NoDeviceError("no Vulkan device matches '" + selector + "' (see --list-devices)");
  }
  const VkPhysicalDevice physical = devices[chosen];
  name_ = infos[chosen].name;
  driver_ = infos[chosen].driver;
  vkGetPhysicalDeviceProperties(physical, &props_);
  vkGetPhysicalDeviceMemoryProperties(physical, &memory_);

  uint32_t qcount = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(physical, &qcount, nullptr);
  std::vector<VkQueueFamilyProperties> families(qcount);
  vkGetPhysicalDeviceQueueFamilyProperties(physical, &qcount, families.data());
  uint32_t family = 0;
  bool found = false;
  for (uint32_t i = 0; i < qcount && !found; ++i)
    if ((families[i].queueFlags & VK_QUEUE_COMPUTE_BIT) && families[i].timestampValidBits > 0) {
      family = i;
      found = true;
    }
  if (!found) throw NoDeviceError("device '" + name_ + "' has no compute queue with timestamps");

  float priority = 1.0f;
  VkDeviceQueueCreateInfo qinfo{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  qinfo.queueFamilyIndex = family;
  qinfo.queueCount = 1;
  qinfo.pQueuePriorities = &priority;
  VkDeviceCreateInfo dinfo{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  dinfo.queueCreateInfoCount = 1;
  dinfo.pQueueCreateInfos = &qinfo;
  VK_CHECK(vkCreateDevice(physical, &dinfo, nullptr, device_.out()));
  vkGetDeviceQueue(device_.get(), family, 0, &queue_);

  pool_ = device_owned(device_.get(), vkDestroyCommandPool);
  VkCommandPoolCreateInfo pinfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pinfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pinfo.queueFamilyIndex = family;
  VK_CHECK(vkCreateCommandPool(device_.get(), &pinfo, nullptr, pool_.out()));
}

uint32_t Device::mappable_memory_type(uint32_t allowed) const {
  const VkMemoryPropertyFlags need = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
  for (VkMemoryPropertyFlags want : {need | VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, need})
    for (uint32_t i = 0; i < memory_.memoryTypeCount; ++i)
      if ((allowed & (1u << i)) && (memory_.memoryTypes[i].propertyFlags & want) == want) return i;
  throw VulkanError(VK_ERROR_FEATURE_NOT_PRESENT, "device '" + name_ + "' has no host-visible coherent memory");
}

}  // namespace sbn
