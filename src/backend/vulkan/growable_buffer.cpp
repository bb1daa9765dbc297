#include "backend/vulkan/growable_buffer.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace face::vulkan {

GrowableBuffer::GrowableBuffer(VkBufferUsageFlags usage, vkc::MemoryKind kind, std::string name)
    : usage_(usage), kind_(kind), name_(std::move(name)) {}

const vkc::Buffer& GrowableBuffer::buffer() const {
  if (!buffer_) throw std::logic_error("buffer '" + name_ + "' is used before it has any memory");
  return *buffer_;
}

namespace {

VkDeviceSize grown_size(VkDeviceSize capacity, VkDeviceSize bytes) {
  VkDeviceSize size = std::max<VkDeviceSize>(capacity, 256);
  while (size < bytes) size *= 2;
  return size;
}

}  // namespace

std::optional<vkc::Buffer> GrowableBuffer::grow(VulkanContext& context, VkDeviceSize bytes) {
  if (buffer_ && buffer_->size() >= bytes) return std::nullopt;
  vkc::Buffer grown(context.device(), grown_size(capacity(), bytes), usage_, kind_, name_);
  std::optional<vkc::Buffer> old = std::move(buffer_);
  buffer_ = std::move(grown);
  ++generation_;
  return old;
}

void GrowableBuffer::reserve(VulkanContext& context, VkDeviceSize bytes, bool keep) {
  if (buffer_ && buffer_->size() >= bytes) return;
  vkc::Buffer grown(context.device(), grown_size(capacity(), bytes), usage_, kind_, name_);
  if (keep && buffer_) {
    if (kind_ == vkc::MemoryKind::kHostVisible) {
      std::memcpy(grown.bytes().data(), buffer_->bytes().data(), buffer_->size());
    } else {
      const vkc::Buffer& old = *buffer_;
      context.run("moving " + name_ + " to a larger buffer", [&](vkc::CommandBuffer& cmd) {
        cmd.buffer_barrier(old, vkc::kComputeWrite, vkc::kTransferRead,
                           "earlier shader writes to " + name_ + " before the copy reads them");
        cmd.copy_buffer(old, grown, old.size());
        cmd.buffer_barrier(grown, vkc::kTransferWrite, vkc::kComputeRead,
                           "the copy into the larger " + name_ + " before shaders read it");
      });
    }
  }
  buffer_ = std::move(grown);
  ++generation_;
}

}  // namespace face::vulkan
