// Command pool on the device's compute queue family; its buffers can be
// reset and re-recorded one by one.
#pragma once

#include <string_view>

#include <vulkan/vulkan.h>

#include "vk/owner.h"

namespace vkc {

class Device;

class CommandPool {
 public:
  CommandPool() = default;
  CommandPool(const Device& device, std::string_view name);

  VkCommandPool handle() const noexcept { return pool_.get(); }

 private:
  Owner<VkCommandPool, VkDevice, DestroyWith<vkDestroyCommandPool>> pool_;
};

}  // namespace vkc
