#pragma once
// A compute pipeline with an explicit layout: storage buffers at bindings 0..n-1 of set 0,
// one push-constant block, and uint32 specialization constants given by id. Owns the set
// layout, the pipeline layout, the pipeline and the descriptor pool with its one set.
#include <vulkan/vulkan.h>

#include <compare>
#include <cstdint>
#include <initializer_list>
#include <vector>

#include "device/buffer.h"
#include "device/device.h"
#include "device/unique_handle.h"

namespace sbn {

// One specialization constant: layout(constant_id = id) in the shader (the ids are in the
// shader's interface header, shaders/*_interface.h).
struct SpecConstant {
  uint32_t id;
  uint32_t value;
  auto operator<=>(const SpecConstant&) const = default;
};

// One storage buffer and the binding it goes to (BINDING_* of the shader's interface header).
struct BufferBinding {
  uint32_t binding;
  const Buffer* buffer;
};

class ComputePipeline {
 public:
  // Throws std::logic_error when two constants share an id.
  ComputePipeline(const Device& device, const uint32_t* spirv, size_t spirv_bytes, uint32_t buffer_count,
                  uint32_t push_constant_bytes, const std::vector<SpecConstant>& specialization);
  ComputePipeline(const ComputePipeline&) = delete;
  ComputePipeline& operator=(const ComputePipeline&) = delete;

  // Points each binding at its buffer (whole range). Keyed, not positional: every binding
  // 0..buffer_count-1 must be named exactly once (std::logic_error otherwise).
  void bind(std::initializer_list<BufferBinding> bindings);

  VkPipeline handle() const { return pipeline_.get(); }
  VkPipelineLayout layout() const { return layout_.get(); }
  VkDescriptorSet descriptor_set() const { return set_; }
  uint32_t push_constant_bytes() const { return push_bytes_; }

 private:
  const Device& device_;
  uint32_t buffer_count_, push_bytes_;
  // Destroyed in reverse order: the pool (and with it the set) first.
  UniqueHandle<VkDescriptorSetLayout> set_layout_;
  UniqueHandle<VkPipelineLayout> layout_;
  UniqueHandle<VkPipeline> pipeline_;
  UniqueHandle<VkDescriptorPool> pool_;
  VkDescriptorSet set_ = VK_NULL_HANDLE;  // freed with pool_
};

}  // namespace sbn
