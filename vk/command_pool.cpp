#include "vk/command_pool.h"

#include <string>
#include <utility>

#include "vk/device.h"
#include "vk/error.h"

namespace vkc {

CommandPool::CommandPool(const Device& device, std::string_view name) : device_(device.handle()) {
  VkCommandPoolCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO;
  info.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  info.queueFamilyIndex = device.queue_family();
  check(vkCreateCommandPool(device_, &info, nullptr, &pool_), "vkCreateCommandPool",
        "creating command pool '" + std::string(name) + "'");
  device.set_name(VK_OBJECT_TYPE_COMMAND_POOL, pool_, name);
}

CommandPool::~CommandPool() { destroy(); }

CommandPool::CommandPool(CommandPool&& other) noexcept
    : device_(std::exchange(other.device_, VK_NULL_HANDLE)),
      pool_(std::exchange(other.pool_, VK_NULL_HANDLE)) {}

CommandPool& CommandPool::operator=(CommandPool&& other) noexcept {
  if (this != &other) {
    destroy();
    device_ = std::exchange(other.device_, VK_NULL_HANDLE);
    pool_ = std::exchange(other.pool_, VK_NULL_HANDLE);
  }
  return *this;
}

void CommandPool::destroy() noexcept {
  if (pool_ == VK_NULL_HANDLE) return;
  vkDestroyCommandPool(device_, pool_, nullptr);
  pool_ = VK_NULL_HANDLE;
}

}  // namespace vkc
