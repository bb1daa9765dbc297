#include "vk/command_pool.h"

#include <string>
#include <utility>

#include "vk/device.h"
#include "vk/error.h"

namespace vkc {

CommandPool::CommandPool(const Device& device, std::string_view name) {
  VkCommandPoolCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO;
  info.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  info.queueFamilyIndex = device.queue_family();
  pool_ = decltype(pool_)::create(device.handle(), vkCreateCommandPool, info, "vkCreateCommandPool",
                                  "creating command pool '" + std::string(name) + "'");
  device.set_name(VK_OBJECT_TYPE_COMMAND_POOL, handle(), name);
}

}  // namespace vkc
