// Pipeline layout: one descriptor set (set = 0) and one compute push-constant
// range starting at offset 0, whose size is the mirrored C++ struct's.
#pragma once

#include <cstdint>
#include <string_view>

#include <vulkan/vulkan.h>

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
  ~PipelineLayout();
  PipelineLayout(const PipelineLayout&) = delete;
  PipelineLayout& operator=(const PipelineLayout&) = delete;
  PipelineLayout(PipelineLayout&& other) noexcept;
  PipelineLayout& operator=(PipelineLayout&& other) noexcept;

  VkPipelineLayout handle() const noexcept { return layout_; }
  std::uint32_t push_constant_bytes() const noexcept { return push_constant_bytes_; }

 private:
  void destroy() noexcept;

  VkDevice device_ = VK_NULL_HANDLE;
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
  std::uint32_t push_constant_bytes_ = 0;
};

}  // namespace vkc
