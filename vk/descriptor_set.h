// One descriptor set, allocated from a DescriptorPool and freed back to it.
// Update helpers write one binding at a time, by binding number.
#pragma once

#include <string>
#include <string_view>

#include <vulkan/vulkan.h>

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
  ~DescriptorSet();
  DescriptorSet(const DescriptorSet&) = delete;
  DescriptorSet& operator=(const DescriptorSet&) = delete;
  DescriptorSet(DescriptorSet&& other) noexcept;
  DescriptorSet& operator=(DescriptorSet&& other) noexcept;

  VkDescriptorSet handle() const noexcept { return set_; }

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
  void destroy() noexcept;

  VkDevice device_ = VK_NULL_HANDLE;
  VkDescriptorPool pool_ = VK_NULL_HANDLE;
  VkDescriptorSet set_ = VK_NULL_HANDLE;
  VkDeviceSize storage_alignment_ = 1;
  VkDeviceSize uniform_alignment_ = 1;
  std::string name_;
};

}  // namespace vkc
