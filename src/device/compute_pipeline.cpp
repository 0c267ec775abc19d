#include "device/compute_pipeline.h"

#include <stdexcept>
#include <string>

#include "device/vk_check.h"

namespace sbn {

ComputePipeline::ComputePipeline(const Device& device, const uint32_t* spirv, size_t spirv_bytes, uint32_t buffer_count,
                                 uint32_t push_constant_bytes, const std::vector<SpecConstant>& specialization)
    : device_(device),
      buffer_count_(buffer_count),
      push_bytes_(push_constant_bytes),
      set_layout_(device_owned(device.handle(), vkDestroyDescriptorSetLayout)),
      layout_(device_owned(device.handle(), vkDestroyPipelineLayout)),
      pipeline_(device_owned(device.handle(), vkDestroyPipeline)),
      pool_(device_owned(device.handle(), vkDestroyDescriptorPool)) {
  for (size_t i = 0; i < specialization.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (specialization[i].id == specialization[j].id)
        throw std::logic_error("ComputePipeline: specialization constant id " + std::to_string(specialization[i].id) +
                               " given twice");
  VkDevice dev = device.handle();
  // Needed only to create the pipeline.
  auto module = device_owned(dev, vkDestroyShaderModule);
  VkShaderModuleCreateInfo minfo{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  minfo.codeSize = spirv_bytes;
  minfo.pCode = spirv;
  VK_CHECK(vkCreateShaderModule(dev, &minfo, nullptr, module.out()));

  std::vector<VkDescriptorSetLayoutBinding> bindings(buffer_count);
  for (uint32_t i = 0; i < buffer_count; ++i)
    bindings[i] = {i, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr};
  VkDescriptorSetLayoutCreateInfo linfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  linfo.bindingCount = buffer_count;
  linfo.pBindings = bindings.data();
  VK_CHECK(vkCreateDescriptorSetLayout(dev, &linfo, nullptr, set_layout_.out()));

  VkPushConstantRange range{VK_SHADER_STAGE_COMPUTE_BIT, 0, push_constant_bytes};
  VkDescriptorSetLayout set_layout = set_layout_.get();
  VkPipelineLayoutCreateInfo plinfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  plinfo.setLayoutCount = 1;
  plinfo.pSetLayouts = &set_layout;
  plinfo.pushConstantRangeCount = push_constant_bytes ? 1 : 0;
  plinfo.pPushConstantRanges = &range;
  VK_CHECK(vkCreatePipelineLayout(dev, &plinfo, nullptr, layout_.out()));

  // Each constant's value sits at offset 4 * index in the data block.
  std::vector<VkSpecializationMapEntry> entries(specialization.size());
  std::vector<uint32_t> values(specialization.size());
  for (uint32_t i = 0; i < specialization.size(); ++i) {
    entries[i] = {specialization[i].id, i * 4u, 4};
    values[i] = specialization[i].value;
  }
  VkSpecializationInfo spec{uint32_t(entries.size()), entries.data(), values.size() * 4, values.data()};
  VkComputePipelineCreateInfo cinfo{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  cinfo.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  cinfo.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  cinfo.stage.module = module.get();
  cinfo.stage.pName = "main";
  cinfo.stage.pSpecializationInfo = specialization.empty() ? nullptr : &spec;
  cinfo.layout = layout_.get();
  VK_CHECK(vkCreateComputePipelines(dev, VK_NULL_HANDLE, 1, &cinfo, nullptr, pipeline_.out()));

  VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, buffer_count};
  VkDescriptorPoolCreateInfo poolinfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  poolinfo.maxSets = 1;
  poolinfo.poolSizeCount = 1;
  poolinfo.pPoolSizes = &size;
  VK_CHECK(vkCreateDescriptorPool(dev, &poolinfo, nullptr, pool_.out()));
  VkDescriptorSetAllocateInfo ainfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  ainfo.descriptorPool = pool_.get();
  ainfo.descriptorSetCount = 1;
  ainfo.pSetLayouts = &set_layout;
  VK_CHECK(vkAllocateDescriptorSets(dev, &ainfo, &set_));
}

void ComputePipeline::bind(std::initializer_list<BufferBinding> bindings) {
  std::vector<const Buffer*> by_binding(buffer_count_, nullptr);
  for (const BufferBinding& b : bindings) {
    if (b.binding >= buffer_count_ || by_binding[b.binding] || !b.buffer)
      throw std::logic_error("ComputePipeline::bind: binding " + std::to_string(b.binding) +
                             " is out of range, given twice or without a buffer");
    by_binding[b.binding] = b.buffer;
  }
  std::vector<VkDescriptorBufferInfo> infos;
  std::vector<VkWriteDescriptorSet> writes;
  infos.reserve(buffer_count_);
  for (uint32_t i = 0; i < buffer_count_; ++i) {
    if (!by_binding[i]) throw std::logic_error("ComputePipeline::bind: binding " + std::to_string(i) + " is missing");
    infos.push_back({by_binding[i]->handle(), 0, VK_WHOLE_SIZE});
    VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    w.dstSet = set_;
    w.dstBinding = i;
    w.descriptorCount = 1;
    w.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    w.pBufferInfo = &infos.back();
    writes.push_back(w);
  }
  vkUpdateDescriptorSets(device_.handle(), uint32_t(writes.size()), writes.data(), 0, nullptr);
}

}  // namespace sbn
