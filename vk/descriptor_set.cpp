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
    : storage_alignment_(device.limits().minStorageBufferOffsetAlignment),
      uniform_alignment_(device.limits().minUniformBufferOffsetAlignment),
      name_(name) {
  const VkDescriptorSetLayout set_layout = layout.handle();
  VkDescriptorSetAllocateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO;
  info.descriptorPool = pool.handle();
  info.descriptorSetCount = 1;
  info.pSetLayouts = &set_layout;
  set_ = decltype(set_)::create_by(
      {device.handle(), pool.handle()},
      [&](VkDescriptorSet* out) { return vkAllocateDescriptorSets(device.handle(), &info, out); },
      "vkAllocateDescriptorSets", "allocating descriptor set '" + name_ + "'");
  device.set_name(VK_OBJECT_TYPE_DESCRIPTOR_SET, handle(), name_);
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
  const VkDescriptorBufferInfo info{buffer.handle(), offset, range};
  VkWriteDescriptorSet write{};
  write.pBufferInfo = &info;
  update(binding, type, write);
}

void DescriptorSet::write_texel(std::uint32_t binding, VkDescriptorType type,
                                const BufferView& view) {
  const VkBufferView texels = view.handle();
  VkWriteDescriptorSet write{};
  write.pTexelBufferView = &texels;
  update(binding, type, write);
}

void DescriptorSet::update(std::uint32_t binding, VkDescriptorType type, VkWriteDescriptorSet write) {
  write.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
  write.dstSet = handle();
  write.dstBinding = binding;
  write.descriptorCount = 1;
  write.descriptorType = type;
  vkUpdateDescriptorSets(set_.parent().device, 1, &write, 0, nullptr);
}

}  // namespace vkc
