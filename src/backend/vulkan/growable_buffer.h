#pragma once
// A buffer that grows by doubling and keeps its contents, with a generation
// number so that the texel views and descriptor sets over it know when to
// follow it to its new memory. Resident per-stream data lives in these, one
// stream after another, so adding a stream costs amortized O(1) copies.

#include "backend/vulkan/vulkan_context.h"

#include <cstdint>
#include <optional>
#include <string>

namespace face::vulkan {

class GrowableBuffer {
 public:
  GrowableBuffer(VkBufferUsageFlags usage, vkc::MemoryKind kind, std::string name);

  // Makes room for `bytes`; when it has to move, the old contents come along
  // if `keep` (a device-side copy, or memcpy for host-visible memory).
  void reserve(VulkanContext& context, VkDeviceSize bytes, bool keep);
  // Makes room for `bytes` without copying anything, and hands back the old
  // buffer when it moved: the caller keeps it alive while a running batch or
  // a pointer it handed out may still use it, and copies what it needs.
  std::optional<vkc::Buffer> grow(VulkanContext& context, VkDeviceSize bytes);

  bool allocated() const { return buffer_.has_value(); }
  const vkc::Buffer& buffer() const;  // throws std::logic_error before the first reserve
  VkDeviceSize capacity() const { return buffer_ ? buffer_->size() : 0; }
  std::uint64_t generation() const { return generation_; }
  const std::string& name() const { return name_; }

 private:
  VkBufferUsageFlags usage_;
  vkc::MemoryKind kind_;
  std::string name_;
  std::optional<vkc::Buffer> buffer_;
  std::uint64_t generation_ = 0;
};

}  // namespace face::vulkan
