// Command pool on the device's compute queue family; its buffers can be
// reset and re-recorded one by one.
#pragma once

#include <string_view>

#include <vulkan/vulkan.h>

namespace vkc {

class Device;

class CommandPool {
 public:
  CommandPool() = default;
  CommandPool(const Device& device, std::string_view name);
  ~CommandPool();
  CommandPool(const CommandPool&) = delete;
  CommandPool& operator=(const CommandPool&) = delete;
  CommandPool(CommandPool&& other) noexcept;
  CommandPool& operator=(CommandPool&& other) noexcept;

  VkCommandPool handle() const noexcept { return pool_; }

 private:
  void destroy() noexcept;

  VkDevice device_ = VK_NULL_HANDLE;
  VkCommandPool pool_ = VK_NULL_HANDLE;
};

}  // namespace vkc
