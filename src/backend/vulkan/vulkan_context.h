#pragma once
// The Vulkan objects of one backend, created in dependency order and
// destroyed in reverse: instance (optional validation), the chosen device,
// a command pool, and one command buffer and fence that every call records,
// submits and waits on with a bounded wait. Also staging copies at offsets
// into device-local buffers, for the data that stays resident.

#include "backend/vulkan/vulkan_options.h"
#include "vk/buffer.h"
#include "vk/command_buffer.h"
#include "vk/command_pool.h"
#include "vk/device.h"
#include "vk/fence.h"
#include "vk/instance.h"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

namespace face::vulkan {

// A host array as the bytes an upload takes.
template <typename T>
std::span<const std::byte> bytes_of(const std::vector<T>& v) {
  return std::as_bytes(std::span<const T>(v));
}

class VulkanContext {
 public:
  // Throws vkc::Error(kNotFound) "no Vulkan device found ..." when there is
  // no usable device, or when the one asked for is not there.
  explicit VulkanContext(const VulkanBackendOptions& options);
  ~VulkanContext();
  VulkanContext(const VulkanContext&) = delete;
  VulkanContext& operator=(const VulkanContext&) = delete;

  const vkc::Instance& instance() const { return instance_; }
  const vkc::Device& device() const { return *device_; }
  std::uint64_t validation_message_count() const { return instance_.message_count(); }

  // Records `record` into the call command buffer, submits it and waits.
  // A wait longer than the fence timeout, or a lost device, throws a
  // vkc::Error naming `purpose`; after a timeout it first waits a bounded
  // while more for the work to drain, so that unwinding frees nothing in use.
  void run(std::string_view purpose, const std::function<void(vkc::CommandBuffer&)>& record);

  // A command buffer recorded once and submitted per batch (the whole-frame
  // path), with its own fence: submit_batch() returns at once, wait_batch()
  // waits as run() does. record() re-records it.
  void record_batch(const std::function<void(vkc::CommandBuffer&)>& record);
  void submit_batch(std::string_view purpose);
  void wait_batch(std::string_view purpose);
  bool batch_pending() const { return batch_pending_; }
  // vkQueueSubmit calls so far, from run(), the uploads and submit_batch().
  std::uint64_t submit_count() const { return submits_; }

  // Blocking staging copies to and from [offset, offset + bytes) of `buffer`
  // (for setup and tests; calls use mapped host-visible buffers).
  void upload(const vkc::Buffer& dst, VkDeviceSize offset, std::span<const std::byte> data);
  struct Upload {
    const vkc::Buffer* dst;
    VkDeviceSize offset;
    std::span<const std::byte> data;
  };
  // Several uploads through one staging buffer and one submit.
  void upload(std::span<const Upload> uploads);
  void download(const vkc::Buffer& src, VkDeviceSize offset, std::span<std::byte> out);

 private:
  const vkc::Buffer& staging(VkDeviceSize bytes);
  // A bounded wait on `fence`; after a timeout, a bounded while more for the
  // work to drain, so that unwinding frees nothing in use.
  void wait_bounded(const vkc::Fence& fence, std::string_view purpose);

  vkc::Instance instance_;
  std::optional<vkc::Device> device_;
  std::optional<vkc::CommandPool> pool_;
  std::optional<vkc::CommandBuffer> cmd_;
  std::optional<vkc::Fence> fence_;
  std::optional<vkc::Buffer> staging_;
  std::optional<vkc::CommandBuffer> batch_cmd_;
  std::optional<vkc::Fence> batch_fence_;
  bool batch_pending_ = false;
  std::uint64_t submits_ = 0;
  std::chrono::nanoseconds timeout_;
};

}  // namespace face::vulkan
