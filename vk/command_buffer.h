// A primary command buffer with record helpers for compute work. Barriers
// take a required `what_it_orders` sentence, which also becomes a debug-utils
// label so captures and validation messages show it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <type_traits>

#include <vulkan/vulkan.h>

#include "vk/debug_utils.h"
#include "vk/owner.h"

namespace vkc {

class Buffer;
class CommandPool;
class ComputePipeline;
class DescriptorSet;
class Device;
class PipelineLayout;
class TimestampQueryPool;

// One side of a memory dependency: which stage, which kind of access.
struct Access {
  VkPipelineStageFlags stage;
  VkAccessFlags access;
};
inline constexpr Access kComputeWrite{VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT};
inline constexpr Access kComputeRead{VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_READ_BIT};
inline constexpr Access kTransferWrite{VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT};
inline constexpr Access kTransferRead{VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_READ_BIT};
inline constexpr Access kHostRead{VK_PIPELINE_STAGE_HOST_BIT, VK_ACCESS_HOST_READ_BIT};
inline constexpr Access kHostWrite{VK_PIPELINE_STAGE_HOST_BIT, VK_ACCESS_HOST_WRITE_BIT};

// Workgroups needed to cover `items` with `group_size` (rounds up).
inline constexpr std::uint32_t group_count(std::uint64_t items, std::uint32_t group_size) {
  return static_cast<std::uint32_t>((items + group_size - 1) / group_size);
}

class CommandBuffer {
 public:
  CommandBuffer() = default;
  CommandBuffer(const Device& device, const CommandPool& pool, std::string_view name);

  VkCommandBuffer handle() const noexcept { return cmd_.get(); }

  // Resets what was recorded before. kOnce: submitted once; kReusable: the
  // recording is submitted again and again (never while still pending).
  enum class Use { kOnce, kReusable };
  void begin(Use use = Use::kOnce);
  void end();

  void bind_pipeline(const ComputePipeline& pipeline);
  void bind_descriptor_set(const PipelineLayout& layout, const DescriptorSet& set,
                           std::uint32_t set_index = 0);
  // `value` is the C++ mirror of the shader's push-constant block.
  template <typename T>
  void push_constants(const PipelineLayout& layout, const T& value) {
    static_assert(std::is_trivially_copyable_v<T>, "push constants are copied bytewise");
    push_constant_bytes(layout, std::as_bytes(std::span<const T, 1>(&value, 1)));
  }
  // Checked against the layout's range.
  void push_constant_bytes(const PipelineLayout& layout, std::span<const std::byte> bytes,
                           std::uint32_t offset = 0);
  // Group counts are checked against maxComputeWorkGroupCount.
  void dispatch(std::uint32_t x, std::uint32_t y = 1, std::uint32_t z = 1);

  // Orders every `src` access before every `dst` access, whatever buffer.
  void memory_barrier(Access src, Access dst, std::string_view what_it_orders);
  // Orders `src` accesses to `buffer` (whole range) before `dst` accesses.
  void buffer_barrier(const Buffer& buffer, Access src, Access dst,
                      std::string_view what_it_orders);
  void copy_buffer(const Buffer& src, const Buffer& dst, VkDeviceSize bytes,
                   VkDeviceSize src_offset = 0, VkDeviceSize dst_offset = 0);
  void fill_buffer(const Buffer& buffer, std::uint32_t value);

  // No-ops when the pool is unsupported (timestampValidBits == 0).
  void reset_queries(const TimestampQueryPool& pool);
  void write_timestamp(const TimestampQueryPool& pool, std::uint32_t index,
                       VkPipelineStageFlagBits stage);

  // Debug-utils label regions; no-ops without the extension.
  void begin_label(std::string_view label) const { debug_utils_.begin_label(handle(), label); }
  void end_label() const { debug_utils_.end_label(handle()); }

 private:
  struct Free {
    void operator()(PoolParent<VkCommandPool> parent, VkCommandBuffer cmd) const noexcept {
      vkFreeCommandBuffers(parent.device, parent.pool, 1, &cmd);
    }
  };
  Owner<VkCommandBuffer, PoolParent<VkCommandPool>, Free> cmd_;
  DebugUtils debug_utils_;
  std::uint32_t max_group_count_[3] = {0, 0, 0};
};

// Opens a label region for its lifetime.
class ScopedLabel {
 public:
  ScopedLabel(const CommandBuffer& cmd, std::string_view label) : cmd_(cmd) { cmd_.begin_label(label); }
  ~ScopedLabel() { cmd_.end_label(); }
  ScopedLabel(const ScopedLabel&) = delete;
  ScopedLabel& operator=(const ScopedLabel&) = delete;

 private:
  const CommandBuffer& cmd_;
};

}  // namespace vkc
