#include "vk/command_buffer.h"

#include <string>
#include <utility>

#include "vk/buffer.h"
#include "vk/command_pool.h"
#include "vk/compute_pipeline.h"
#include "vk/descriptor_set.h"
#include "vk/device.h"
#include "vk/error.h"
#include "vk/pipeline_layout.h"
#include "vk/query_pool.h"

namespace vkc {

CommandBuffer::CommandBuffer(const Device& device, const CommandPool& pool, std::string_view name)
    : device_(device.handle()), pool_(pool.handle()), debug_utils_(device.debug_utils()) {
  for (int i = 0; i < 3; ++i) max_group_count_[i] = device.limits().maxComputeWorkGroupCount[i];
  VkCommandBufferAllocateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO;
  info.commandPool = pool_;
  info.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  info.commandBufferCount = 1;
  check(vkAllocateCommandBuffers(device_, &info, &cmd_), "vkAllocateCommandBuffers",
        "allocating command buffer '" + std::string(name) + "'");
  device.set_name(VK_OBJECT_TYPE_COMMAND_BUFFER, cmd_, name);
}

CommandBuffer::~CommandBuffer() { destroy(); }

CommandBuffer::CommandBuffer(CommandBuffer&& other) noexcept
    : device_(std::exchange(other.device_, VK_NULL_HANDLE)),
      pool_(std::exchange(other.pool_, VK_NULL_HANDLE)),
      cmd_(std::exchange(other.cmd_, VK_NULL_HANDLE)),
      debug_utils_(other.debug_utils_) {
  for (int i = 0; i < 3; ++i) max_group_count_[i] = other.max_group_count_[i];
}

CommandBuffer& CommandBuffer::operator=(CommandBuffer&& other) noexcept {
  if (this != &other) {
    destroy();
    device_ = std::exchange(other.device_, VK_NULL_HANDLE);
    pool_ = std::exchange(other.pool_, VK_NULL_HANDLE);
    cmd_ = std::exchange(other.cmd_, VK_NULL_HANDLE);
    debug_utils_ = other.debug_utils_;
    for (int i = 0; i < 3; ++i) max_group_count_[i] = other.max_group_count_[i];
  }
  return *this;
}

void CommandBuffer::destroy() noexcept {
  if (cmd_ == VK_NULL_HANDLE) return;
  vkFreeCommandBuffers(device_, pool_, 1, &cmd_);
  cmd_ = VK_NULL_HANDLE;
}

void CommandBuffer::begin(Use use) {
  VkCommandBufferBeginInfo info{};
  info.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
  info.flags = use == Use::kOnce ? VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT : 0;
  check(vkBeginCommandBuffer(cmd_, &info), "vkBeginCommandBuffer", "starting to record commands");
}

void CommandBuffer::end() {
  check(vkEndCommandBuffer(cmd_), "vkEndCommandBuffer", "finishing recording commands");
}

void CommandBuffer::bind_pipeline(const ComputePipeline& pipeline) {
  vkCmdBindPipeline(cmd_, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.handle());
}

void CommandBuffer::bind_descriptor_set(const PipelineLayout& layout, const DescriptorSet& set,
                                        std::uint32_t set_index) {
  const VkDescriptorSet handle = set.handle();
  vkCmdBindDescriptorSets(cmd_, VK_PIPELINE_BIND_POINT_COMPUTE, layout.handle(), set_index, 1,
                          &handle, 0, nullptr);
}

void CommandBuffer::push_constant_bytes(const PipelineLayout& layout,
                                        std::span<const std::byte> bytes, std::uint32_t offset) {
  if (offset % 4 != 0 || bytes.size() % 4 != 0 || offset + bytes.size() > layout.push_constant_bytes()) {
    fail(ErrorKind::kInvalidArgument,
         "push constants [" + std::to_string(offset) + ", " + std::to_string(offset + bytes.size()) +
             ") do not fit the layout's " + std::to_string(layout.push_constant_bytes()) +
             "-byte range in multiples of 4");
  }
  vkCmdPushConstants(cmd_, layout.handle(), VK_SHADER_STAGE_COMPUTE_BIT, offset,
                     static_cast<std::uint32_t>(bytes.size()), bytes.data());
}

void CommandBuffer::dispatch(std::uint32_t x, std::uint32_t y, std::uint32_t z) {
  const std::uint32_t counts[3] = {x, y, z};
  for (int i = 0; i < 3; ++i) {
    if (counts[i] == 0 || counts[i] > max_group_count_[i]) {
      fail(ErrorKind::kInvalidArgument,
           "dispatch of " + std::to_string(x) + "x" + std::to_string(y) + "x" + std::to_string(z) +
               " workgroups: each count must be in [1, maxComputeWorkGroupCount " +
               std::to_string(max_group_count_[i]) + "]");
    }
  }
  vkCmdDispatch(cmd_, x, y, z);
}

void CommandBuffer::memory_barrier(Access src, Access dst, std::string_view what_it_orders) {
  if (what_it_orders.empty()) fail(ErrorKind::kInvalidArgument, "a memory barrier must say what it orders");
  debug_utils_.insert_label(cmd_, "barrier: " + std::string(what_it_orders));
  VkMemoryBarrier barrier{};
  barrier.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER;
  barrier.srcAccessMask = src.access;
  barrier.dstAccessMask = dst.access;
  vkCmdPipelineBarrier(cmd_, src.stage, dst.stage, 0, 1, &barrier, 0, nullptr, 0, nullptr);
}

void CommandBuffer::buffer_barrier(const Buffer& buffer, Access src, Access dst,
                                   std::string_view what_it_orders) {
  if (what_it_orders.empty()) {
    fail(ErrorKind::kInvalidArgument, "a barrier on '" + buffer.name() + "' must say what it orders");
  }
  debug_utils_.insert_label(cmd_, "barrier: " + std::string(what_it_orders));
  VkBufferMemoryBarrier barrier{};
  barrier.sType = VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER;
  barrier.srcAccessMask = src.access;
  barrier.dstAccessMask = dst.access;
  barrier.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.buffer = buffer.handle();
  barrier.offset = 0;
  barrier.size = VK_WHOLE_SIZE;
  vkCmdPipelineBarrier(cmd_, src.stage, dst.stage, 0, 0, nullptr, 1, &barrier, 0, nullptr);
}

void CommandBuffer::copy_buffer(const Buffer& src, const Buffer& dst, VkDeviceSize bytes,
                                VkDeviceSize src_offset, VkDeviceSize dst_offset) {
  if (bytes == 0 || src_offset + bytes > src.size() || dst_offset + bytes > dst.size()) {
    fail(ErrorKind::kInvalidArgument, "copy of " + std::to_string(bytes) + " bytes from '" +
                                          src.name() + "' to '" + dst.name() +
                                          "' is empty or leaves one of the buffers");
  }
  const VkBufferCopy region{src_offset, dst_offset, bytes};
  vkCmdCopyBuffer(cmd_, src.handle(), dst.handle(), 1, &region);
}

void CommandBuffer::fill_buffer(const Buffer& buffer, std::uint32_t value) {
  vkCmdFillBuffer(cmd_, buffer.handle(), 0, VK_WHOLE_SIZE, value);
}

void CommandBuffer::reset_queries(const TimestampQueryPool& pool) {
  if (!pool.supported()) return;
  vkCmdResetQueryPool(cmd_, pool.handle(), 0, pool.count());
}

void CommandBuffer::write_timestamp(const TimestampQueryPool& pool, std::uint32_t index,
                                    VkPipelineStageFlagBits stage) {
  if (!pool.supported()) return;
  if (index >= pool.count()) {
    fail(ErrorKind::kInvalidArgument, "timestamp query " + std::to_string(index) +
                                          " is outside the pool's " + std::to_string(pool.count()));
  }
  vkCmdWriteTimestamp(cmd_, stage, pool.handle(), index);
}

}  // namespace vkc
