#pragma once
// A compute pipeline with an explicit layout: storage buffers at bindings 0..n-1 of set 0,
// one push-constant block, and uint32 specialization constants with ids 0..k-1.
#include <vulkan/vulkan.h>

#include <cstdint>
#include <initializer_list>
#include <vector>

#include "device/buffer.h"
#include "device/device.h"

namespace sbn {

class ComputePipeline {
 public:
  ComputePipeline(const Device& device, const uint32_t* spirv, size_t spirv_bytes, uint32_t buffer_count,
                  uint32_t push_constant_bytes, const std::vector<uint32_t>& specialization);
  ~ComputePipeline();
  ComputePipeline(const ComputePipeline&) = delete;
  ComputePipeline& operator=(const ComputePipeline&) = delete;

  // Points binding i at buffers[i] (whole range).
  void bind(std::initializer_list<const Buffer*> buffers);

  VkPipeline handle() const { return pipeline_; }
  VkPipelineLayout layout() const { return layout_; }
  VkDescriptorSet descriptor_set() const { return set_; }
  uint32_t push_constant_bytes() const { return push_bytes_; }

 private:
  const Device& device_;
  uint32_t buffer_count_, push_bytes_;
  VkShaderModule module_ = VK_NULL_HANDLE;
  VkDescriptorSetLayout set_layout_ = VK_NULL_HANDLE;
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
  VkPipeline pipeline_ = VK_NULL_HANDLE;
  VkDescriptorPool pool_ = VK_NULL_HANDLE;
  VkDescriptorSet set_ = VK_NULL_HANDLE;
};

}  // namespace sbn
