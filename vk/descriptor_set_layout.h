// Descriptor set layout for compute: bindings by number and type, all
// visible to the compute stage. Binding numbers come from the shader's
// shared interface header, never from position.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include <vulkan/vulkan.h>

#include "vk/owner.h"

namespace vkc {

class Device;

struct Binding {
  std::uint32_t binding;  // layout(binding = N) in the shader.
  VkDescriptorType type;  // e.g. VK_DESCRIPTOR_TYPE_STORAGE_BUFFER.
  std::uint32_t count = 1;
};

class DescriptorSetLayout {
 public:
  DescriptorSetLayout() = default;
  DescriptorSetLayout(const Device& device, std::vector<Binding> bindings, std::string_view name);

  VkDescriptorSetLayout handle() const noexcept { return layout_.get(); }
  const std::vector<Binding>& bindings() const noexcept { return bindings_; }

 private:
  Owner<VkDescriptorSetLayout, VkDevice, DestroyWith<vkDestroyDescriptorSetLayout>> layout_;
  std::vector<Binding> bindings_;
};

}  // namespace vkc
