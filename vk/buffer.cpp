#include "vk/buffer.h"

#include <utility>

#include "vk/device.h"
#include "vk/error.h"

namespace vkc {

Buffer::Buffer(const Device& device, VkDeviceSize size, VkBufferUsageFlags usage, MemoryKind kind,
               std::string_view name)
    : device_(device.handle()), size_(size), kind_(kind), name_(name) {
  if (size == 0) fail(ErrorKind::kInvalidArgument, "buffer '" + name_ + "' has size 0");
  // Every buffer can be staged, copied and filled; this costs nothing on the drivers we target.
  usage |= VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;
  usage_ = usage;
  VkBufferCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO;
  info.size = size;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  check(vkCreateBuffer(device_, &info, nullptr, &buffer_), "vkCreateBuffer",
        "creating buffer '" + name_ + "' of " + std::to_string(size) + " bytes");
  device.set_name(VK_OBJECT_TYPE_BUFFER, buffer_, name_);
  try {
    VkMemoryRequirements requirements;
    vkGetBufferMemoryRequirements(device_, buffer_, &requirements);
    memory_ = DeviceMemory(device, requirements, kind, name_);
    check(vkBindBufferMemory(device_, buffer_, memory_.handle(), 0), "vkBindBufferMemory",
          "binding the memory of buffer '" + name_ + "'");
  } catch (...) {
    destroy();  // The constructor did not finish, so ~Buffer will not run.
    throw;
  }
}

Buffer::~Buffer() { destroy(); }

Buffer::Buffer(Buffer&& other) noexcept
    : device_(std::exchange(other.device_, VK_NULL_HANDLE)),
      buffer_(std::exchange(other.buffer_, VK_NULL_HANDLE)),
      memory_(std::move(other.memory_)),
      size_(std::exchange(other.size_, 0)),
      usage_(other.usage_),
      kind_(other.kind_),
      name_(std::move(other.name_)) {}

Buffer& Buffer::operator=(Buffer&& other) noexcept {
  if (this != &other) {
    destroy();
    device_ = std::exchange(other.device_, VK_NULL_HANDLE);
    buffer_ = std::exchange(other.buffer_, VK_NULL_HANDLE);
    memory_ = std::move(other.memory_);
    size_ = std::exchange(other.size_, 0);
    usage_ = other.usage_;
    kind_ = other.kind_;
    name_ = std::move(other.name_);
  }
  return *this;
}

void Buffer::destroy() noexcept {
  if (buffer_ != VK_NULL_HANDLE) {
    vkDestroyBuffer(device_, buffer_, nullptr);
    buffer_ = VK_NULL_HANDLE;
  }
  memory_ = DeviceMemory();  // Frees the memory after the buffer that used it.
}

std::span<std::byte> Buffer::bytes() const {
  if (!memory_.mapped()) {
    fail(ErrorKind::kInvalidArgument,
         "buffer '" + name_ + "' is not host-visible; use vk/transfer.h to read or write it");
  }
  return {static_cast<std::byte*>(memory_.mapped()), static_cast<std::size_t>(size_)};
}

}  // namespace vkc
