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
    : debug_utils_(device.debug_utils()) {
  for (int i = 0; i < 3; ++i) max_group_count_[i] = device.limits().maxComputeWorkGroupCount[i];
  VkCommandBufferAllocateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO;
  info.commandPool = pool.handle();
  info.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  info.commandBufferCount = 1;
  cmd_ = decltype(cmd_)::create_by(
      {device.handle(), pool.handle()},
      [&](VkCommandBuffer* out) { return vkAllocateCommandBuffers(device.handle(), &info, out); },
      "vkAllocateCommandBuffers", "allocating command buffer '" + std::string(name) + "'");
  device.set_name(VK_OBJECT_TYPE_COMMAND_BUFFER, handle(), name);
}

void CommandBuffer::begin(Use use) {
  VkCommandBufferBeginInfo info{};
  info.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
  info.flags = use == Use::kOnce ? VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT : 0;
  check(vkBeginCommandBuffer(handle(), &info), "vkBeginCommandBuffer", "starting to record commands");
}

void CommandBuffer::end() {
  check(vkEndCommandBuffer(handle()), "vkEndCommandBuffer", "finishing recording commands");
}

void CommandBuffer::bind_pipeline(const ComputePipeline& pipeline) {
  vkCmdBindPipeline(handle(), VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.handle());
}

void CommandBuffer::bind_descriptor_set(const PipelineLayout& layout, const DescriptorSet& set,
                                        std::uint32_t set_index) {
  const VkDescriptorSet descriptors = set.handle();
  vkCmdBindDescriptorSets(handle(), VK_PIPELINE_BIND_POINT_COMPUTE, layout.handle(), set_index, 1,
                          &descriptors, 0, nullptr);
}

void CommandBuffer::push_constant_bytes(const PipelineLayout& layout,
                                        std::span<const std::byte> bytes, std::uint32_t offset) {
  if (offset % 4 != 0 || bytes.size() % 4 != 0 || offset + bytes.size() > layout.push_constant_bytes()) {
    fail(ErrorKind::kInvalidArgument,
         "push constants [" + std::to_string(offset) + ", " + std::to_string(offset + bytes.size()) +
             ") do not fit the layout's " + std::to_string(layout.push_constant_bytes()) +
             "-byte range in multiples of 4");
  }
  vkCmdPushConstants(handle(), layout.handle(), VK_SHADER_STAGE_COMPUTE_BIT, offset,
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
  vkCmdDispatch(handle(), x, y, z);
}

void CommandBuffer::memory_barrier(Access src, Access dst, std::string_view what_it_orders) {
  if (what_it_orders.empty()) fail(ErrorKind::kInvalidArgument, "a memory barrier must say what it orders");
  debug_utils_.insert_label(handle(), "barrier: " + std::string(what_it_orders));
  VkMemoryBarrier barrier{};
  barrier.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER;
  barrier.srcAccessMask = src.access;
  barrier.dstAccessMask = dst.access;
  vkCmdPipelineBarrier(handle(), src.stage, dst.stage, 0, 1, &barrier, 0, nullptr, 0, nullptr);
}

void CommandBuffer::buffer_barrier(const Buffer& buffer, Access src, Access dst,
                                   std::string_view what_it_orders) {
  if (what_it_orders.empty()) {
    fail(ErrorKind::kInvalidArgument, "a barrier on '" + buffer.name() + "' must say what it orders");
  }
  debug_utils_.insert_label(handle(), "barrier: " + std::string(what_it_orders));
  VkBufferMemoryBarrier barrier{};
  barrier.sType = VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER;
  barrier.srcAccessMask = src.access;
  barrier.dstAccessMask = dst.access;
  barrier.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.buffer = buffer.handle();
  barrier.offset = 0;
  barrier.size = VK_WHOLE_SIZE;
  vkCmdPipelineBarrier(handle(), src.stage, dst.stage, 0, 0, nullptr, 1, &barrier, 0, nullptr);
}

void CommandBuffer::copy_buffer(const Buffer& src, const Buffer& dst, VkDeviceSize bytes,
                                VkDeviceSize src_offset, VkDeviceSize dst_offset) {
  if (bytes == 0 || src_offset + bytes > src.size() || dst_offset + bytes > dst.size()) {
    fail(ErrorKind::kInvalidArgument, "copy of " + std::to_string(bytes) + " bytes from '" +
                                          src.name() + "' to '" + dst.name() +
                                          "' is empty or leaves one of the buffers");
  }
  const VkBufferCopy region{src_offset, dst_offset, bytes};
  vkCmdCopyBuffer(handle(), src.handle(), dst.handle(), 1, &region);
}

void CommandBuffer::fill_buffer(const Buffer& buffer, std::uint32_t value) {
  vkCmdFillBuffer(handle(), buffer.handle(), 0, VK_WHOLE_SIZE, value);
}

void CommandBuffer::reset_queries(const TimestampQueryPool& pool) {
  if (!pool.supported()) return;
  vkCmdResetQueryPool(handle(), pool.handle(), 0, pool.count());
}

void CommandBuffer::write_timestamp(const TimestampQueryPool& pool, std::uint32_t index,
                                    VkPipelineStageFlagBits stage) {
  if (!pool.supported()) return;
  if (index >= pool.count()) {
    fail(ErrorKind::kInvalidArgument, "timestamp query " + std::to_string(index) +
                                          " is outside the pool's " + std::to_string(pool.count()));
  }
  vkCmdWriteTimestamp(handle(), stage, pool.handle(), index);
}

}  // namespace vkc
