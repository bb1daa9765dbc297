// One descriptor set, allocated from a DescriptorPool and freed back to it.
// Update helpers write one binding at a time, by binding number.
#pragma once

#include <string>
#include <string_view>

#include <vulkan/vulkan.h>

#include "vk/owner.h"

namespace vkc {

class Buffer;
class BufferView;
class DescriptorPool;
class DescriptorSetLayout;
class Device;

class DescriptorSet {
 public:
  DescriptorSet() = default;
  DescriptorSet(const Device& device, const DescriptorPool& pool, const DescriptorSetLayout& layout,
                std::string_view name);

  VkDescriptorSet handle() const noexcept { return set_.get(); }

  // `offset` must be a multiple of minStorageBufferOffsetAlignment
  // (minUniformBufferOffsetAlignment for uniform buffers); checked here.
  void write_storage_buffer(std::uint32_t binding, const Buffer& buffer, VkDeviceSize offset = 0,
                            VkDeviceSize range = VK_WHOLE_SIZE);
  void write_uniform_buffer(std::uint32_t binding, const Buffer& buffer, VkDeviceSize offset = 0,
                            VkDeviceSize range = VK_WHOLE_SIZE);
  void write_uniform_texel_buffer(std::uint32_t binding, const BufferView& view);
  void write_storage_texel_buffer(std::uint32_t binding, const BufferView& view);

 private:
  void write_buffer(std::uint32_t binding, VkDescriptorType type, const Buffer& buffer,
                    VkDeviceSize offset, VkDeviceSize range, VkDeviceSize alignment);
  void write_texel(std::uint32_t binding, VkDescriptorType type, const BufferView& view);
  // `write` carries the descriptor's info; the rest is filled in here.
  void update(std::uint32_t binding, VkDescriptorType type, VkWriteDescriptorSet write);
  struct Free {
    void operator()(PoolParent<VkDescriptorPool> parent, VkDescriptorSet set) const noexcept {
      // vkFreeDescriptorSets only returns VK_SUCCESS; nothing to report.
      (void)vkFreeDescriptorSets(parent.device, parent.pool, 1, &set);
    }
  };
  Owner<VkDescriptorSet, PoolParent<VkDescriptorPool>, Free> set_;
  VkDeviceSize storage_alignment_ = 1;
  VkDeviceSize uniform_alignment_ = 1;
  std::string name_;
};

}  // namespace vkc
