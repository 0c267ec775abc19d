#include "device/buffer.h"

#include "device/vk_check.h"

namespace sbn {

Buffer::Buffer(const Device& device, VkDeviceSize size)
    : memory_(device_owned(device.handle(), vkFreeMemory)),  // unmaps implicitly
      buffer_(device_owned(device.handle(), vkDestroyBuffer)),
      size_(size) {
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = size;
  info.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  VK_CHECK(vkCreateBuffer(device.handle(), &info, nullptr, buffer_.out()));
  VkMemoryRequirements req;
  vkGetBufferMemoryRequirements(device.handle(), buffer_.get(), &req);
  VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  alloc.allocationSize = req.size;
  alloc.memoryTypeIndex = device.mappable_memory_type(req.memoryTypeBits);
  VK_CHECK(vkAllocateMemory(device.handle(), &alloc, nullptr, memory_.out()));
  VK_CHECK(vkBindBufferMemory(device.handle(), buffer_.get(), memory_.get(), 0));
  VK_CHECK(vkMapMemory(device.handle(), memory_.get(), 0, VK_WHOLE_SIZE, 0, &mapped_));
}

}  // namespace sbn
