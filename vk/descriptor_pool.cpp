#include "vk/descriptor_pool.h"

#include <string>
#include <utility>

#include "vk/device.h"
#include "vk/error.h"

namespace vkc {

DescriptorPool::DescriptorPool(const Device& device, std::uint32_t max_sets,
                               const std::vector<VkDescriptorPoolSize>& sizes,
                               std::string_view name)
    : device_(device.handle()) {
  VkDescriptorPoolCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO;
  info.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
  info.maxSets = max_sets;
  info.poolSizeCount = static_cast<std::uint32_t>(sizes.size());
  info.pPoolSizes = sizes.data();
  check(vkCreateDescriptorPool(device_, &info, nullptr, &pool_), "vkCreateDescriptorPool",
        "creating descriptor pool '" + std::string(name) + "'");
  device.set_name(VK_OBJECT_TYPE_DESCRIPTOR_POOL, pool_, name);
}

DescriptorPool::~DescriptorPool() { destroy(); }

DescriptorPool::DescriptorPool(DescriptorPool&& other) noexcept
    : device_(std::exchange(other.device_, VK_NULL_HANDLE)),
      pool_(std::exchange(other.pool_, VK_NULL_HANDLE)) {}

DescriptorPool& DescriptorPool::operator=(DescriptorPool&& other) noexcept {
  if (this != &other) {
    destroy();
    device_ = std::exchange(other.device_, VK_NULL_HANDLE);
    pool_ = std::exchange(other.pool_, VK_NULL_HANDLE);
  }
  return *this;
}

void DescriptorPool::destroy() noexcept {
  if (pool_ == VK_NULL_HANDLE) return;
  vkDestroyDescriptorPool(device_, pool_, nullptr);
  pool_ = VK_NULL_HANDLE;
}

}  // namespace vkc
