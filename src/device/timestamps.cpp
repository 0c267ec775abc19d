#include "device/timestamps.h"

#include "device/vk_check.h"

namespace sbn {

Timestamps::Timestamps(const Device& device, uint32_t count)
    : device_(device),
      pool_(device_owned(device.handle(), vkDestroyQueryPool)),
      count_(count),
      period_ns_(device.properties().limits.timestampPeriod) {
  VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
  info.queryType = VK_QUERY_TYPE_TIMESTAMP;
  info.queryCount = count;
  VK_CHECK(vkCreateQueryPool(device.handle(), &info, nullptr, pool_.out()));
}

void Timestamps::reset(VkCommandBuffer cmd) { vkCmdResetQueryPool(cmd, pool_.get(), 0, count_); }

void Timestamps::write(VkCommandBuffer cmd, uint32_t index) {
  vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, pool_.get(), index);
}

double Timestamps::seconds_between(uint32_t from, uint32_t to) const {
  uint64_t t[2];
  VK_CHECK(vkGetQueryPoolResults(device_.handle(), pool_.get(), from, 1, sizeof(uint64_t), &t[0], sizeof(uint64_t),
                                 VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
  VK_CHECK(vkGetQueryPoolResults(device_.handle(), pool_.get(), to, 1, sizeof(uint64_t), &t[1], sizeof(uint64_t),
                                 VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
  return double(t[1] - t[0]) * period_ns_ * 1e-9;
}

}  // namespace sbn
