#include "vk/descriptor_pool.h"

#include <string>
#include <utility>

#include "vk/device.h"
#include "vk/error.h"

namespace vkc {

DescriptorPool::DescriptorPool(const Device& device, std::uint32_t max_sets,
                               const std::vector<VkDescriptorPoolSize>& sizes,
                               std::string_view name) {
  VkDescriptorPoolCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO;
  info.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
  info.maxSets = max_sets;
  info.poolSizeCount = static_cast<std::uint32_t>(sizes.size());
  info.pPoolSizes = sizes.data();
  pool_ = decltype(pool_)::create(device.handle(), vkCreateDescriptorPool, info,
                                  "vkCreateDescriptorPool",
                                  "creating descriptor pool '" + std::string(name) + "'");
  device.set_name(VK_OBJECT_TYPE_DESCRIPTOR_POOL, handle(), name);
}

}  // namespace vkc
