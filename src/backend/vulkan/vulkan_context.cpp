#include "backend/vulkan/vulkan_context.h"

#include "vk/error.h"
#include "vk/physical_device.h"

#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace face::vulkan {
namespace {

vkc::InstanceOptions instance_options(const VulkanBackendOptions& options) {
  vkc::InstanceOptions out;
  out.application_name = "cca tracker (Vulkan backend)";
  out.validation = options.validation ? vkc::Validation::kRequired : vkc::Validation::kOff;
  out.synchronization_validation = options.validation && options.synchronization_validation;
  out.on_message = options.on_validation_message;
  out.log = options.log;
  out.on_object_name = options.on_object_name;
  return out;
}

// Without any Vulkan driver the loader fails instance creation itself.
vkc::Instance make_instance(const VulkanBackendOptions& options) {
  try {
    return vkc::Instance(instance_options(options));
  } catch (const vkc::Error& e) {
    if (e.result() != VK_ERROR_INCOMPATIBLE_DRIVER) throw;
    throw vkc::Error(vkc::ErrorKind::kNotFound, e.result(),
                     std::string("no Vulkan device found (no driver: ") + e.what() +
                         "); install one, e.g. mesa-vulkan-drivers for lavapipe");
  }
}

}  // namespace

VulkanContext::VulkanContext(const VulkanBackendOptions& options)
    : instance_(make_instance(options)), timeout_(options.fence_timeout) {
  vkc::DeviceSelection selection;
  selection.selector = options.device;
  selection.log = options.log;
  device_.emplace(instance_, vkc::select_physical_device(instance_, selection));
  pool_.emplace(*device_, "face backend command pool");
  cmd_.emplace(*device_, *pool_, "face backend call");
  fence_.emplace(*device_, "face backend call done");
  batch_cmd_.emplace(*device_, *pool_, "face backend batch");
  batch_fence_.emplace(*device_, "face backend batch done");
}

VulkanContext::~VulkanContext() {
  // Members go in reverse order; the device waits for idle before it goes.
  staging_.reset();
  batch_fence_.reset();
  batch_cmd_.reset();
  fence_.reset();
  cmd_.reset();
  pool_.reset();
  device_.reset();
}

void VulkanContext::run(std::string_view purpose, const std::function<void(vkc::CommandBuffer&)>& record) {
  cmd_->begin();
  record(*cmd_);
  cmd_->end();
  fence_->reset();
  device_->submit(*cmd_, *fence_, purpose);
  ++submits_;
  wait_bounded(*fence_, purpose);
}

void VulkanContext::wait_bounded(const vkc::Fence& fence, std::string_view purpose) {
  try {
    fence.wait(purpose, timeout_);
  } catch (const vkc::Error& e) {
    if (e.kind() == vkc::ErrorKind::kTimeout) {
      // Give the late work a bounded while longer to finish (or the device
      // to report its loss), so that the buffers it uses are not freed under
      // it when the error unwinds; then report the wait that ran out.
      try {
        fence.wait(purpose, vkc::kDefaultFenceTimeout);
      } catch (const vkc::Error&) {
      }
    }
    throw;
  }
}

void VulkanContext::record_batch(const std::function<void(vkc::CommandBuffer&)>& record) {
  if (batch_pending_) throw std::logic_error("the batch command buffer is re-recorded while it runs");
  batch_cmd_->begin(vkc::CommandBuffer::Use::kReusable);
  record(*batch_cmd_);
  batch_cmd_->end();
}

void VulkanContext::submit_batch(std::string_view purpose) {
  if (batch_pending_) throw std::logic_error("a batch is submitted before the previous one was waited for");
  batch_fence_->reset();
  device_->submit(*batch_cmd_, *batch_fence_, purpose);
  ++submits_;
  batch_pending_ = true;
}

void VulkanContext::wait_batch(std::string_view purpose) {
  if (!batch_pending_) throw std::logic_error("no batch to wait for");
  // Pending until the fence says otherwise: a failed wait leaves the batch
  // pending, so that nothing re-records or frees what it may still use.
  wait_bounded(*batch_fence_, purpose);
  batch_pending_ = false;
}

const vkc::Buffer& VulkanContext::staging(VkDeviceSize bytes) {
  if (!staging_ || staging_->size() < bytes) {
    staging_.reset();
    staging_.emplace(*device_, std::max<VkDeviceSize>(bytes, 1 << 16),
                     VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                     vkc::MemoryKind::kHostVisible, "face backend staging");
  }
  return *staging_;
}

void VulkanContext::upload(const vkc::Buffer& dst, VkDeviceSize offset, std::span<const std::byte> data) {
  const Upload one{&dst, offset, data};
  upload({&one, 1});
}

void VulkanContext::upload(std::span<const Upload> uploads) {
  VkDeviceSize total = 0;
  for (const Upload& u : uploads) total += vkc::align_up(u.data.size(), 16);
  if (total == 0) return;
  const vkc::Buffer& stage = staging(total);
  std::vector<VkDeviceSize> at;
  VkDeviceSize next = 0;
  for (const Upload& u : uploads) {
    std::memcpy(stage.bytes().data() + next, u.data.data(), u.data.size());
    at.push_back(next);
    next += vkc::align_up(u.data.size(), 16);
  }
  run("uploading " + std::to_string(uploads.size()) + " resident arrays", [&](vkc::CommandBuffer& cmd) {
    // The host writes above are ordered before the copies by vkQueueSubmit.
    for (std::size_t i = 0; i < uploads.size(); ++i) {
      if (uploads[i].data.empty()) continue;
      cmd.copy_buffer(stage, *uploads[i].dst, uploads[i].data.size(), at[i], uploads[i].offset);
    }
    for (const Upload& u : uploads) {
      if (u.data.empty()) continue;
      cmd.buffer_barrier(*u.dst, vkc::kTransferWrite, vkc::kComputeRead,
                         "the staging copy into " + u.dst->name() + " before later shaders read it");
    }
  });
}

void VulkanContext::download(const vkc::Buffer& src, VkDeviceSize offset, std::span<std::byte> out) {
  if (out.empty()) return;
  const vkc::Buffer& stage = staging(out.size());
  run("the download from " + src.name(), [&](vkc::CommandBuffer& cmd) {
    cmd.buffer_barrier(src, vkc::kComputeWrite, vkc::kTransferRead,
                       "earlier shader writes to " + src.name() + " before the copy reads them");
    cmd.copy_buffer(src, stage, out.size(), offset, 0);
    cmd.buffer_barrier(stage, vkc::kTransferWrite, vkc::kHostRead,
                       "the copy into the staging buffer before the host reads it");
  });
  std::memcpy(out.data(), stage.bytes().data(), out.size());
}

}  // namespace face::vulkan
