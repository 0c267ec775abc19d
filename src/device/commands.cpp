#include "device/commands.h"

#include "device/vk_check.h"

namespace sbn {

Commands::Commands(const Device& device)
    : device_(device),
      cmd_([dev = device.handle(), pool = device.command_pool()](VkCommandBuffer c) {
        vkFreeCommandBuffers(dev, pool, 1, &c);
      }),
      fence_(device_owned(device.handle(), vkDestroyFence)) {
  VkCommandBufferAllocateInfo ainfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  ainfo.commandPool = device.command_pool();
  ainfo.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  ainfo.commandBufferCount = 1;
  VK_CHECK(vkAllocateCommandBuffers(device.handle(), &ainfo, cmd_.out()));
  VkFenceCreateInfo finfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VK_CHECK(vkCreateFence(device.handle(), &finfo, nullptr, fence_.out()));
}

VkCommandBuffer Commands::begin() {
  VK_CHECK(vkResetCommandBuffer(cmd_.get(), 0));
  VkCommandBufferBeginInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  info.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VK_CHECK(vkBeginCommandBuffer(cmd_.get(), &info));
  return cmd_.get();
}

void Commands::dispatch(const ComputePipeline& pipeline, uint32_t groups, const void* push_constants) {
  vkCmdBindPipeline(cmd_.get(), VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.handle());
  VkDescriptorSet set = pipeline.descriptor_set();
  vkCmdBindDescriptorSets(cmd_.get(), VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.layout(), 0, 1, &set, 0, nullptr);
  if (pipeline.push_constant_bytes())
    vkCmdPushConstants(cmd_.get(), pipeline.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, pipeline.push_constant_bytes(),
                       push_constants);
  vkCmdDispatch(cmd_.get(), groups, 1, 1);
}

void Commands::barrier() {
  VkMemoryBarrier b{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  b.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT;
  b.dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT;
  vkCmdPipelineBarrier(cmd_.get(), VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                       VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 1, &b, 0, nullptr, 0, nullptr);
}

void Commands::fill(const Buffer& buffer, VkDeviceSize offset, VkDeviceSize bytes, uint32_t value) {
  vkCmdFillBuffer(cmd_.get(), buffer.handle(), offset, bytes, value);
}

void Commands::submit_and_wait() {
  // Device writes become visible to the host's reads of the mapped buffers.
  VkMemoryBarrier b{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  b.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT;
  b.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
  vkCmdPipelineBarrier(cmd_.get(), VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                       VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &b, 0, nullptr, 0, nullptr);
  VK_CHECK(vkEndCommandBuffer(cmd_.get()));
  VkSubmitInfo info{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  info.commandBufferCount = 1;
  VkCommandBuffer cmd = cmd_.get();
  info.pCommandBuffers = &cmd;
  VkFence fence = fence_.get();
  VK_CHECK(vkResetFences(device_.handle(), 1, &fence));
  VK_CHECK(vkQueueSubmit(device_.queue(), 1, &info, fence));
  VK_CHECK(vkWaitForFences(device_.handle(), 1, &fence, VK_TRUE, UINT64_MAX));
}

}  // namespace sbn
