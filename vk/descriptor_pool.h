// Descriptor pool whose sets can be freed one by one (each DescriptorSet
// frees itself). Destroy every set before its pool: declare the pool first.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include <vulkan/vulkan.h>

#include "vk/owner.h"

namespace vkc {

class Device;

class DescriptorPool {
 public:
  DescriptorPool() = default;
  // `sizes`: how many descriptors of each type all sets together may use.
  DescriptorPool(const Device& device, std::uint32_t max_sets,
                 const std::vector<VkDescriptorPoolSize>& sizes, std::string_view name);

  VkDescriptorPool handle() const noexcept { return pool_.get(); }

 private:
  Owner<VkDescriptorPool, VkDevice, DestroyWith<vkDestroyDescriptorPool>> pool_;
};

}  // namespace vkc
