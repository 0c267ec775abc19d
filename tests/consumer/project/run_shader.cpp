// Runs points.comp (compiled at build time with the table headers #included) on the first
// Vulkan device (lavapipe under ctest) and checks what it wrote against the .bin files:
// every point bit for bit, and the header checksums against the .bin payload checksums.
// With SBN_VALIDATION=1 the validation layer is on and any ERROR message fails the run.
// usage: run_shader DATA_DIR
#include <vulkan/vulkan.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <stdexcept>
#include <string>
#include <vector>

#include <sbn/table_loader.h>

#include "points_spv.h"  // const uint32_t points_spv[] (glslangValidator --vn)

namespace {

void check(VkResult r, const char* what) {
  if (r != VK_SUCCESS) throw std::runtime_error(std::string(what) + " failed: VkResult " + std::to_string(r));
}

int validation_errors = 0;
VKAPI_ATTR VkBool32 VKAPI_CALL on_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                          VkDebugUtilsMessageTypeFlagsEXT,
                                          const VkDebugUtilsMessengerCallbackDataEXT* d, void*) {
  if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) {
    ++validation_errors;
    std::fprintf(stderr, "validation: %s\n", d->pMessage);
  }
  return VK_FALSE;
}

sbn::LoadedTable load(const std::string& path) {
  sbn::TableLoad r = sbn::load_table(path);
  if (!r.ok()) throw std::runtime_error(path + ": " + r.message);
  if (r.table.encoding != sbn::Encoding::Float32) throw std::runtime_error(path + ": expected a float32 table");
  return r.table;
}

struct Buffer {
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  void* mapped = nullptr;
};

int run(const std::string& dir) {
  sbn::LoadedTable small = load(dir + "/sbn_0032.bin"), large = load(dir + "/sbn_2048.bin");
  const bool validation = std::getenv("SBN_VALIDATION") && std::string(std::getenv("SBN_VALIDATION")) == "1";

  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.apiVersion = VK_API_VERSION_1_1;
  VkDebugUtilsMessengerCreateInfoEXT messenger_info{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  messenger_info.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  messenger_info.messageType =
      VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT;
  messenger_info.pfnUserCallback = on_message;
  const char* layer = "VK_LAYER_KHRONOS_validation";
  const char* extension = VK_EXT_DEBUG_UTILS_EXTENSION_NAME;
  VkInstanceCreateInfo ici{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  ici.pApplicationInfo = &app;
  if (validation) {
    ici.pNext = &messenger_info;  // also reports problems of vkCreateInstance itself
    ici.enabledLayerCount = 1;
    ici.ppEnabledLayerNames = &layer;
    ici.enabledExtensionCount = 1;
    ici.ppEnabledExtensionNames = &extension;
  }
  VkInstance instance;
  check(vkCreateInstance(&ici, nullptr, &instance), "vkCreateInstance");
  VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
  if (validation) {
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance, "vkCreateDebugUtilsMessengerEXT"));
    if (!create) throw std::runtime_error("vkCreateDebugUtilsMessengerEXT missing");
    check(create(instance, &messenger_info, nullptr, &messenger), "vkCreateDebugUtilsMessengerEXT");
  }
  uint32_t count = 1;
  VkPhysicalDevice physical;
  VkResult r = vkEnumeratePhysicalDevices(instance, &count, &physical);
  if ((r != VK_SUCCESS && r != VK_INCOMPLETE) || count == 0) throw std::runtime_error("no Vulkan device");

  uint32_t families = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(physical, &families, nullptr);
  std::vector<VkQueueFamilyProperties> props(families);
  vkGetPhysicalDeviceQueueFamilyProperties(physical, &families, props.data());
  uint32_t family = 0;
  while (family < families && !(props[family].queueFlags & VK_QUEUE_COMPUTE_BIT)) ++family;
  if (family == families) throw std::runtime_error("no compute queue");
  float priority = 1.0f;
  VkDeviceQueueCreateInfo qci{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  qci.queueFamilyIndex = family;
  qci.queueCount = 1;
  qci.pQueuePriorities = &priority;
  VkDeviceCreateInfo dci{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  dci.queueCreateInfoCount = 1;
  dci.pQueueCreateInfos = &qci;
  VkDevice device;
  check(vkCreateDevice(physical, &dci, nullptr, &device), "vkCreateDevice");
  VkQueue queue;
  vkGetDeviceQueue(device, family, 0, &queue);

  VkPhysicalDeviceMemoryProperties mem;
  vkGetPhysicalDeviceMemoryProperties(physical, &mem);
  auto make_buffer = [&](VkDeviceSize size) {
    Buffer b;
    VkBufferCreateInfo bci{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    bci.size = size;
    bci.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    check(vkCreateBuffer(device, &bci, nullptr, &b.buffer), "vkCreateBuffer");
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(device, b.buffer, &req);
    const VkMemoryPropertyFlags want = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
    uint32_t type = 0;
    while (type < mem.memoryTypeCount &&
           !((req.memoryTypeBits & (1u << type)) && (mem.memoryTypes[type].propertyFlags & want) == want))
      ++type;
    if (type == mem.memoryTypeCount) throw std::runtime_error("no host-visible coherent memory");
    VkMemoryAllocateInfo mai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    mai.allocationSize = req.size;
    mai.memoryTypeIndex = type;
    check(vkAllocateMemory(device, &mai, nullptr, &b.memory), "vkAllocateMemory");
    check(vkBindBufferMemory(device, b.buffer, b.memory, 0), "vkBindBufferMemory");
    check(vkMapMemory(device, b.memory, 0, VK_WHOLE_SIZE, 0, &b.mapped), "vkMapMemory");
    return b;
  };
  const size_t points_bytes = 12 * size_t(small.n + large.n);
  Buffer in = make_buffer(large.payload.size()), out = make_buffer(points_bytes), sums = make_buffer(16);
  std::memcpy(in.mapped, large.payload.data(), large.payload.size());  // the .bin payload, as stored
  std::memset(out.mapped, 0xff, points_bytes);
  std::memset(sums.mapped, 0, 16);

  VkDescriptorSetLayoutBinding bindings[3];
  for (uint32_t i = 0; i < 3; ++i)
    bindings[i] = {i, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr};
  VkDescriptorSetLayoutCreateInfo dslci{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  dslci.bindingCount = 3;
  dslci.pBindings = bindings;
  VkDescriptorSetLayout set_layout;
  check(vkCreateDescriptorSetLayout(device, &dslci, nullptr, &set_layout), "vkCreateDescriptorSetLayout");
  VkPipelineLayoutCreateInfo plci{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  plci.setLayoutCount = 1;
  plci.pSetLayouts = &set_layout;
  VkPipelineLayout layout;
  check(vkCreatePipelineLayout(device, &plci, nullptr, &layout), "vkCreatePipelineLayout");
  VkShaderModuleCreateInfo smci{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  smci.codeSize = sizeof points_spv;
  smci.pCode = points_spv;
  VkShaderModule module;
  check(vkCreateShaderModule(device, &smci, nullptr, &module), "vkCreateShaderModule");
  VkComputePipelineCreateInfo cpci{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  cpci.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
                nullptr,
                0,
                VK_SHADER_STAGE_COMPUTE_BIT,
                module,
                "main",
                nullptr};
  cpci.layout = layout;
  // The driver's compile of the const-array table at the default cut-off, bounded: on
  // lavapipe the work happens partly at pipeline creation, mostly at the first dispatch.
  // Process CPU time (every thread), so a loaded machine does not move it much.
  const std::clock_t compile_start = std::clock();
  VkPipeline pipeline;
  check(vkCreateComputePipelines(device, VK_NULL_HANDLE, 1, &cpci, nullptr, &pipeline), "vkCreateComputePipelines");

  VkDescriptorPoolSize pool_size{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 3};
  VkDescriptorPoolCreateInfo dpci{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  dpci.maxSets = 1;
  dpci.poolSizeCount = 1;
  dpci.pPoolSizes = &pool_size;
  VkDescriptorPool pool;
  check(vkCreateDescriptorPool(device, &dpci, nullptr, &pool), "vkCreateDescriptorPool");
  VkDescriptorSetAllocateInfo dsai{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  dsai.descriptorPool = pool;
  dsai.descriptorSetCount = 1;
  dsai.pSetLayouts = &set_layout;
  VkDescriptorSet set;
  check(vkAllocateDescriptorSets(device, &dsai, &set), "vkAllocateDescriptorSets");
  VkDescriptorBufferInfo infos[3] = {
      {in.buffer, 0, VK_WHOLE_SIZE}, {out.buffer, 0, VK_WHOLE_SIZE}, {sums.buffer, 0, VK_WHOLE_SIZE}};
  VkWriteDescriptorSet writes[3];
  for (uint32_t i = 0; i < 3; ++i) {
    writes[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    writes[i].dstSet = set;
    writes[i].dstBinding = i;
    writes[i].descriptorCount = 1;
    writes[i].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    writes[i].pBufferInfo = &infos[i];
  }
  vkUpdateDescriptorSets(device, 3, writes, 0, nullptr);

  VkCommandPoolCreateInfo cpoci{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  cpoci.queueFamilyIndex = family;
  VkCommandPool command_pool;
  check(vkCreateCommandPool(device, &cpoci, nullptr, &command_pool), "vkCreateCommandPool");
  VkCommandBufferAllocateInfo cbai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  cbai.commandPool = command_pool;
  cbai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  cbai.commandBufferCount = 1;
  VkCommandBuffer cmd;
  check(vkAllocateCommandBuffers(device, &cbai, &cmd), "vkAllocateCommandBuffers");
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  check(vkBeginCommandBuffer(cmd, &begin), "vkBeginCommandBuffer");
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout, 0, 1, &set, 0, nullptr);
  vkCmdDispatch(cmd, (large.n + 63) / 64, 1, 1);
  VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER, nullptr, VK_ACCESS_SHADER_WRITE_BIT,
                          VK_ACCESS_HOST_READ_BIT};
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &barrier, 0,
                       nullptr, 0, nullptr);
  check(vkEndCommandBuffer(cmd), "vkEndCommandBuffer");
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &cmd;
  check(vkQueueSubmit(queue, 1, &submit, VK_NULL_HANDLE), "vkQueueSubmit");
  check(vkQueueWaitIdle(queue), "vkQueueWaitIdle");
  const double compile_seconds = double(std::clock() - compile_start) / CLOCKS_PER_SEC;

  // Compare: the points bit for bit, the payload checksum of what the shader read, and the
  // checksums the header macros carry.
  int failures = 0;
  const auto* got = static_cast<const uint8_t*>(out.mapped);
  if (std::memcmp(got, small.xyz.data(), 12 * size_t(small.n)) != 0) {
    std::fprintf(stderr, "run_shader: sbn_0032 points (const array) differ from sbn_0032.bin\n");
    ++failures;
  }
  if (std::memcmp(got + 12 * size_t(small.n), large.xyz.data(), 12 * size_t(large.n)) != 0) {
    std::fprintf(stderr, "run_shader: sbn_2048 points (storage buffer) differ from sbn_2048.bin\n");
    ++failures;
  }
  if (sbn::fnv1a64(got, 12 * size_t(small.n)) != small.checksum ||
      sbn::fnv1a64(got + 12 * size_t(small.n), 12 * size_t(large.n)) != large.checksum) {
    std::fprintf(stderr, "run_shader: checksum of the shader's points differs from the .bin's\n");
    ++failures;
  }
  // docs/library.md: the const array of 32 points costs lavapipe ~0.3 s of CPU (64: ~1.2 s, 1024: minutes).
  constexpr double kCompileBoundSeconds = 20;
  if (compile_seconds > kCompileBoundSeconds) {
    std::fprintf(stderr, "run_shader: pipeline creation and first dispatch took %.1f s of CPU (bound %.0f s)\n",
                 compile_seconds, kCompileBoundSeconds);
    ++failures;
  }
  const auto* s = static_cast<const uint32_t*>(sums.mapped);
  if ((uint64_t(s[0]) << 32 | s[1]) != small.checksum || (uint64_t(s[2]) << 32 | s[3]) != large.checksum) {
    std::fprintf(stderr, "run_shader: the headers' CHECKSUM_HI/LO differ from the .bin checksums\n");
    ++failures;
  }

  vkDestroyCommandPool(device, command_pool, nullptr);
  vkDestroyDescriptorPool(device, pool, nullptr);
  vkDestroyPipeline(device, pipeline, nullptr);
  vkDestroyShaderModule(device, module, nullptr);
  vkDestroyPipelineLayout(device, layout, nullptr);
  vkDestroyDescriptorSetLayout(device, set_layout, nullptr);
  for (Buffer* b : {&in, &out, &sums}) {
    vkDestroyBuffer(device, b->buffer, nullptr);
    vkFreeMemory(device, b->memory, nullptr);
  }
  vkDestroyDevice(device, nullptr);
  if (messenger)
    reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance, "vkDestroyDebugUtilsMessengerEXT"))(instance, messenger, nullptr);
  vkDestroyInstance(instance, nullptr);
  if (validation_errors) std::fprintf(stderr, "run_shader: %d validation errors\n", validation_errors);
  if (failures || validation_errors) return 1;
  std::printf(
      "run_shader: %u + %u points and both checksums match the .bin files%s; pipeline + first dispatch %.2f s CPU\n",
      small.n, large.n, validation ? " (validation on)" : "", compile_seconds);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: run_shader DATA_DIR\n");
    return 2;
  }
  // Mesa's shader cache would hide the driver's compile time from the bound below.
  setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);
  try {
    return run(argv[1]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "run_shader: %s\n", e.what());
    return 1;
  }
}
