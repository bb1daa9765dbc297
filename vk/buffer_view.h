// Texel buffer views: a typed window on a buffer that shaders read with
// texelFetch (uniform texel buffer) or imageLoad/imageStore (storage texel
// buffer). On lavapipe texelFetch is much faster than per-lane SSBO loads
// (see Quirks::is_software_rasterizer).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include <vulkan/vulkan.h>

#include "vk/owner.h"

namespace vkc {

class Buffer;
class Device;

// Bytes per texel for the formats vkc knows; 0 for any other.
std::uint32_t texel_size(VkFormat format);
std::string format_name(VkFormat format);  // "VK_FORMAT_R32_SFLOAT"

class BufferView {
 public:
  BufferView() = default;
  // Checks before Vulkan does, with clear messages: the buffer has a texel
  // usage, the format supports it, `offset` is a multiple of
  // minTexelBufferOffsetAlignment and the texel count fits
  // maxTexelBufferElements. `range` VK_WHOLE_SIZE means "to the end,
  // rounded down to whole texels".
  BufferView(const Device& device, const Buffer& buffer, VkFormat format, std::string_view name,
             VkDeviceSize offset = 0, VkDeviceSize range = VK_WHOLE_SIZE);

  VkBufferView handle() const noexcept { return view_.get(); }
  VkFormat format() const noexcept { return format_; }
  VkDeviceSize texel_count() const noexcept { return texel_count_; }

 private:
  Owner<VkBufferView, VkDevice, DestroyWith<vkDestroyBufferView>> view_;
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  VkDeviceSize texel_count_ = 0;
};

}  // namespace vkc
