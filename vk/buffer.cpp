#include "vk/buffer.h"

#include <utility>

#include "vk/device.h"
#include "vk/error.h"

namespace vkc {

Buffer::Buffer(const Device& device, VkDeviceSize size, VkBufferUsageFlags usage, MemoryKind kind,
               std::string_view name)
    : size_(size), kind_(kind), name_(name) {
  if (size == 0) fail(ErrorKind::kInvalidArgument, "buffer '" + name_ + "' has size 0");
  // Every buffer can be staged, copied and filled; this costs nothing on the drivers we target.
  usage |= VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;
  usage_ = usage;
  VkBufferCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO;
  info.size = size;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  buffer_ = decltype(buffer_)::create(device.handle(), vkCreateBuffer, info, "vkCreateBuffer",
                                      "creating buffer '" + name_ + "' of " + std::to_string(size) +
                                          " bytes");
  device.set_name(VK_OBJECT_TYPE_BUFFER, handle(), name_);
  VkMemoryRequirements requirements;
  vkGetBufferMemoryRequirements(device.handle(), handle(), &requirements);
  memory_ = DeviceMemory(device, requirements, kind, name_);
  check(vkBindBufferMemory(device.handle(), handle(), memory_.handle(), 0), "vkBindBufferMemory",
        "binding the memory of buffer '" + name_ + "'");
}

std::span<std::byte> Buffer::bytes() const {
  if (!memory_.mapped()) {
    fail(ErrorKind::kInvalidArgument,
         "buffer '" + name_ + "' is not host-visible; use vk/transfer.h to read or write it");
  }
  return {static_cast<std::byte*>(memory_.mapped()), static_cast<std::size_t>(size_)};
}

}  // namespace vkc
