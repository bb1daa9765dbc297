// Descriptor set layout for compute: bindings by number and type, all
// visible to the compute stage. Binding numbers come from the shader's
// shared interface header, never from position.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include <vulkan/vulkan.h>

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
  ~DescriptorSetLayout();
  DescriptorSetLayout(const DescriptorSetLayout&) = delete;
  DescriptorSetLayout& operator=(const DescriptorSetLayout&) = delete;
  DescriptorSetLayout(DescriptorSetLayout&& other) noexcept;
  DescriptorSetLayout& operator=(DescriptorSetLayout&& other) noexcept;

  VkDescriptorSetLayout handle() const noexcept { return layout_; }
  const std::vector<Binding>& bindings() const noexcept { return bindings_; }

 private:
  void destroy() noexcept;

  VkDevice device_ = VK_NULL_HANDLE;
  VkDescriptorSetLayout layout_ = VK_NULL_HANDLE;
  std::vector<Binding> bindings_;
};

}  // namespace vkc
