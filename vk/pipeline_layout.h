// Pipeline layout: one descriptor set (set = 0) and one compute push-constant
// range starting at offset 0, whose size is the mirrored C++ struct's.
#pragma once

#include <cstdint>
#include <string_view>

#include <vulkan/vulkan.h>

#include "vk/owner.h"

namespace vkc {

class DescriptorSetLayout;
class Device;

class PipelineLayout {
 public:
  PipelineLayout() = default;
  // `push_constant_bytes` 0 means no push constants; otherwise a multiple of
  // 4 no larger than maxPushConstantsSize (128 bytes guaranteed).
  PipelineLayout(const Device& device, const DescriptorSetLayout& set_layout,
                 std::uint32_t push_constant_bytes, std::string_view name);

  VkPipelineLayout handle() const noexcept { return layout_.get(); }
  std::uint32_t push_constant_bytes() const noexcept { return push_constant_bytes_; }

 private:
  Owner<VkPipelineLayout, VkDevice, DestroyWith<vkDestroyPipelineLayout>> layout_;
  std::uint32_t push_constant_bytes_ = 0;
};

}  // namespace vkc
