#include "vk/memory.h"

#include <string>
#include <utility>

#include "vk/device.h"
#include "vk/error.h"
#include "vk/testing.h"

namespace vkc {

const char* memory_kind_name(MemoryKind kind) {
  return kind == MemoryKind::kHostVisible ? "host-visible" : "device-local";
}

std::optional<std::uint32_t> find_memory_type(const VkPhysicalDeviceMemoryProperties& properties,
                                              std::uint32_t type_bits,
                                              VkMemoryPropertyFlags required,
                                              VkMemoryPropertyFlags preferred) {
  std::optional<std::uint32_t> fallback;
  for (std::uint32_t i = 0; i < properties.memoryTypeCount; ++i) {
    if (!(type_bits & (1u << i))) continue;
    const VkMemoryPropertyFlags flags = properties.memoryTypes[i].propertyFlags;
    if ((flags & required) != required) continue;
    if ((flags & preferred) == preferred) return i;
    if (!fallback) fallback = i;
  }
  return fallback;
}

DeviceMemory::DeviceMemory(const Device& device, const VkMemoryRequirements& requirements,
                           MemoryKind kind, std::string_view name)
    : size_(requirements.size) {
  const std::string what = "allocating " + std::to_string(requirements.size) + " bytes of " +
                           memory_kind_name(kind) + " memory for '" + std::string(name) + "'";
  const VkPhysicalDeviceMemoryProperties& properties = device.physical().memory;
  std::optional<std::uint32_t> type;
  if (kind == MemoryKind::kHostVisible) {
    type = find_memory_type(properties, requirements.memoryTypeBits,
                            VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT,
                            VK_MEMORY_PROPERTY_HOST_CACHED_BIT);
  } else {
    type = find_memory_type(properties, requirements.memoryTypeBits, 0,
                            VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  }
  if (!type) fail(ErrorKind::kNotFound, "no suitable memory type while " + what);
  memory_type_ = *type;
  const VkDeviceSize heap_size = properties.memoryHeaps[properties.memoryTypes[*type].heapIndex].size;
  const std::string heap = " (memory type " + std::to_string(*type) + ", heap of " +
                           std::to_string(heap_size) + " bytes)";

  if (testing::consume_allocation_failure()) {
    throw Error(ErrorKind::kOutOfDeviceMemory, VK_ERROR_OUT_OF_DEVICE_MEMORY,
                describe_failure(VK_ERROR_OUT_OF_DEVICE_MEMORY, "vkAllocateMemory", what + heap) +
                    " [injected by vkc::testing::fail_next_allocations]");
  }
  VkMemoryAllocateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO;
  info.allocationSize = requirements.size;
  info.memoryTypeIndex = *type;
  memory_ = decltype(memory_)::create(device.handle(), vkAllocateMemory, info, "vkAllocateMemory",
                                      what + heap);
  device.set_name(VK_OBJECT_TYPE_DEVICE_MEMORY, handle(), name);

  if (kind == MemoryKind::kHostVisible) {
    check(vkMapMemory(device.handle(), handle(), 0, VK_WHOLE_SIZE, 0, &mapped_), "vkMapMemory",
          "mapping the memory of '" + std::string(name) + "'");
  }
}

}  // namespace vkc
