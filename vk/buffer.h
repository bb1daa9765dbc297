// A VkBuffer with its own dedicated memory. Host-visible buffers stay mapped
// for their whole life (coherent: no flush/invalidate needed); device-local
// ones are filled and read through vk/transfer.h. Every buffer gets
// TRANSFER_SRC/DST usage in addition to the caller's.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>

#include <vulkan/vulkan.h>

#include "vk/memory.h"
#include "vk/owner.h"

namespace vkc {

class Device;

// Usual usages, combinable with |.
inline constexpr VkBufferUsageFlags kStorageBuffer = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
inline constexpr VkBufferUsageFlags kUniformBuffer = VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT;
inline constexpr VkBufferUsageFlags kUniformTexelBuffer = VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT;
inline constexpr VkBufferUsageFlags kStorageTexelBuffer = VK_BUFFER_USAGE_STORAGE_TEXEL_BUFFER_BIT;

class Buffer {
 public:
  Buffer() = default;
  // `name` is the debug-utils name and appears in every error about it.
  Buffer(const Device& device, VkDeviceSize size, VkBufferUsageFlags usage, MemoryKind kind,
         std::string_view name);

  VkBuffer handle() const noexcept { return buffer_.get(); }
  VkDeviceSize size() const noexcept { return size_; }
  VkBufferUsageFlags usage() const noexcept { return usage_; }
  MemoryKind kind() const noexcept { return kind_; }
  const std::string& name() const noexcept { return name_; }
  bool is_mapped() const noexcept { return memory_.mapped() != nullptr; }

  // The persistent mapping; throws vkc::Error(kInvalidArgument) for
  // device-local buffers.
  std::span<std::byte> bytes() const;
  template <typename T>
  std::span<T> as() const {
    static_assert(std::is_trivially_copyable_v<T>);
    const std::span<std::byte> b = bytes();
    return {reinterpret_cast<T*>(b.data()), b.size() / sizeof(T)};
  }

 private:
  // The memory is declared first so that it is freed after the buffer bound
  // to it (a move-assignment frees it first, which Vulkan allows).
  DeviceMemory memory_;
  Owner<VkBuffer, VkDevice, DestroyWith<vkDestroyBuffer>> buffer_;
  VkDeviceSize size_ = 0;
  VkBufferUsageFlags usage_ = 0;
  MemoryKind kind_ = MemoryKind::kHostVisible;
  std::string name_;
};

}  // namespace vkc
