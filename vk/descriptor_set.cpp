#include "vk/descriptor_set.h"

#include <utility>

#include "vk/buffer.h"
#include "vk/buffer_view.h"
#include "vk/descriptor_pool.h"
#include "vk/descriptor_set_layout.h"
#include "vk/device.h"
#include "vk/error.h"

namespace vkc {

DescriptorSet::DescriptorSet(const Device& device, const DescriptorPool& pool,
                             const DescriptorSetLayout& layout, std::string_view name)
    : device_(device.handle()),
      pool_(pool.handle()),
      storage_alignment_(device.limits().minStorageBufferOffsetAlignment),
      uniform_alignment_(device.limits().minUniformBufferOffsetAlignment),
      name_(name) {
  const VkDescriptorSetLayout set_layout = layout.handle();
  VkDescriptorSetAllocateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO;
  info.descriptorPool = pool_;
  info.descriptorSetCount = 1;
  info.pSetLayouts = &set_layout;
  check(vkAllocateDescriptorSets(device_, &info, &set_), "vkAllocateDescriptorSets",
        "allocating descriptor set '" + name_ + "'");
  device.set_name(VK_OBJECT_TYPE_DESCRIPTOR_SET, set_, name_);
}

DescriptorSet::~DescriptorSet() { destroy(); }

DescriptorSet::DescriptorSet(DescriptorSet&& other) noexcept
    : device_(std::exchange(other.device_, VK_NULL_HANDLE)),
      pool_(std::exchange(other.pool_, VK_NULL_HANDLE)),
      set_(std::exchange(other.set_, VK_NULL_HANDLE)),
      storage_alignment_(other.storage_alignment_),
      uniform_alignment_(other.uniform_alignment_),
      name_(std::move(other.name_)) {}

DescriptorSet& DescriptorSet::operator=(DescriptorSet&& other) noexcept {
  if (this != &other) {
    destroy();
    device_ = std::exchange(other.device_, VK_NULL_HANDLE);
    pool_ = std::exchange(other.pool_, VK_NULL_HANDLE);
    set_ = std::exchange(other.set_, VK_NULL_HANDLE);
    storage_alignment_ = other.storage_alignment_;
    uniform_alignment_ = other.uniform_alignment_;
    name_ = std::move(other.name_);
  }
  return *this;
}

void DescriptorSet::destroy() noexcept {
  if (set_ == VK_NULL_HANDLE) return;
  // vkFreeDescriptorSets only returns VK_SUCCESS; nothing to report.
  (void)vkFreeDescriptorSets(device_, pool_, 1, &set_);
  set_ = VK_NULL_HANDLE;
}

void DescriptorSet::write_storage_buffer(std::uint32_t binding, const Buffer& buffer,
                                         VkDeviceSize offset, VkDeviceSize range) {
  write_buffer(binding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, buffer, offset, range,
               storage_alignment_);
}

void DescriptorSet::write_uniform_buffer(std::uint32_t binding, const Buffer& buffer,
                                         VkDeviceSize offset, VkDeviceSize range) {
  write_buffer(binding, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, buffer, offset, range,
               uniform_alignment_);
}

void DescriptorSet::write_uniform_texel_buffer(std::uint32_t binding, const BufferView& view) {
  write_texel(binding, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, view);
}

void DescriptorSet::write_storage_texel_buffer(std::uint32_t binding, const BufferView& view) {
  write_texel(binding, VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER, view);
}

void DescriptorSet::write_buffer(std::uint32_t binding, VkDescriptorType type,
                                 const Buffer& buffer, VkDeviceSize offset, VkDeviceSize range,
                                 VkDeviceSize alignment) {
  if (offset % alignment != 0) {
    fail(ErrorKind::kInvalidArgument,
         "descriptor set '" + name_ + "' binding " + std::to_string(binding) + ": offset " +
             std::to_string(offset) + " into buffer '" + buffer.name() +
             "' is not a multiple of the device's offset alignment " + std::to_string(alignment));
  }
  VkDescriptorBufferInfo info{buffer.handle(), offset, range};
  VkWriteDescriptorSet write{};
  write.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
  write.dstSet = set_;
  write.dstBinding = binding;
  write.descriptorCount = 1;
  write.descriptorType = type;
  write.pBufferInfo = &info;
  vkUpdateDescriptorSets(device_, 1, &write, 0, nullptr);
}

void DescriptorSet::write_texel(std::uint32_t binding, VkDescriptorType type,
                                const BufferView& view) {
  const VkBufferView handle = view.handle();
  VkWriteDescriptorSet write{};
  write.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
  write.dstSet = set_;
  write.dstBinding = binding;
  write.descriptorCount = 1;
  write.descriptorType = type;
  write.pTexelBufferView = &handle;
  vkUpdateDescriptorSets(device_, 1, &write, 0, nullptr);
}

}  // namespace vkc
