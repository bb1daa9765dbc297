// Device memory: memory-type choice, allocation with a clear failure
// message (bytes and purpose), and persistent mapping of host-visible memory.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include <vulkan/vulkan.h>

#include "vk/owner.h"

namespace vkc {

class Device;

enum class MemoryKind {
  kHostVisible,  // HOST_VISIBLE | HOST_COHERENT, persistently mapped (HOST_CACHED preferred).
  kDeviceLocal,  // DEVICE_LOCAL; filled and read back through a staging copy (vk/transfer.h).
};

const char* memory_kind_name(MemoryKind kind);

inline constexpr VkDeviceSize align_up(VkDeviceSize value, VkDeviceSize alignment) {
  return alignment <= 1 ? value : (value + alignment - 1) / alignment * alignment;
}

// Lowest-index type allowed by `type_bits` with all of `required`, choosing
// one that also has all of `preferred` when there is one.
std::optional<std::uint32_t> find_memory_type(const VkPhysicalDeviceMemoryProperties& properties,
                                              std::uint32_t type_bits,
                                              VkMemoryPropertyFlags required,
                                              VkMemoryPropertyFlags preferred);

class DeviceMemory {
 public:
  DeviceMemory() = default;
  // Throws vkc::Error(kOutOfDeviceMemory) naming `size` bytes and `name`,
  // also when vkc::testing::fail_next_allocations() asked for it.
  DeviceMemory(const Device& device, const VkMemoryRequirements& requirements, MemoryKind kind,
               std::string_view name);

  VkDeviceMemory handle() const noexcept { return memory_.get(); }
  VkDeviceSize size() const noexcept { return size_; }
  std::uint32_t memory_type() const noexcept { return memory_type_; }
  // nullptr unless host-visible (and once moved from).
  void* mapped() const noexcept { return memory_ ? mapped_ : nullptr; }

 private:
  // vkFreeMemory also unmaps (Vulkan spec, vkFreeMemory).
  Owner<VkDeviceMemory, VkDevice, DestroyWith<vkFreeMemory>> memory_;
  VkDeviceSize size_ = 0;
  std::uint32_t memory_type_ = 0;
  void* mapped_ = nullptr;
};

}  // namespace vkc
