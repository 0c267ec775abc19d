#include "device/buffer.h"

#include "device/vk_check.h"

namespace sbn {

Buffer::Buffer(const Device& device, VkDeviceSize size) : device_(device), size_(size) {
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = size;
  info.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT |
               VK_BUFFER_USAGE_TRANSFER_DST_BIT;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  VK_CHECK(vkCreateBuffer(device.handle(), &info, nullptr, &buffer_));
  VkMemoryRequirements req;
  vkGetBufferMemoryRequirements(device.handle(), buffer_, &req);
  VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  alloc.allocationSize = req.size;
  alloc.memoryTypeIndex = device.mappable_memory_type(req.memoryTypeBits);
  VK_CHECK(vkAllocateMemory(device.handle(), &alloc, nullptr, &memory_));
  VK_CHECK(vkBindBufferMemory(device.handle(), buffer_, memory_, 0));
  VK_CHECK(vkMapMemory(device.handle(), memory_, 0, VK_WHOLE_SIZE, 0, &mapped_));
}

Buffer::~Buffer() {
  if (buffer_) vkDestroyBuffer(device_.handle(), buffer_, nullptr);
  if (memory_) vkFreeMemory(device_.handle(), memory_, nullptr);  // unmaps implicitly
}

}  // namespace sbn
