#include "vk/device.h"

#include <string>
#include <utility>

#include "vk/command_buffer.h"
#include "vk/error.h"
#include "vk/fence.h"
#include "vk/instance.h"

namespace vkc {

Device::Device(const Instance& instance, const PhysicalDevice& physical)
    : physical_(physical), debug_utils_(instance.debug_utils()) {
  if (!physical.info.usable()) {
    fail(ErrorKind::kUnsupported, "cannot create a device on " + physical.info.describe());
  }
  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queue_info{};
  queue_info.sType = VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO;
  queue_info.queueFamilyIndex = physical.compute_queue_family;
  queue_info.queueCount = 1;
  queue_info.pQueuePriorities = &priority;

  VkDeviceCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO;
  info.queueCreateInfoCount = 1;
  info.pQueueCreateInfos = &queue_info;
  device_ = decltype(device_)::create_by(
      {}, [&](VkDevice* out) { return vkCreateDevice(physical.handle, &info, nullptr, out); },
      "vkCreateDevice", "creating the logical device on " + physical.info.name);
  vkGetDeviceQueue(handle(), physical.compute_queue_family, 0, &queue_);
  set_name(VK_OBJECT_TYPE_DEVICE, handle(), "vkc device");
  set_name(VK_OBJECT_TYPE_QUEUE, queue_, "vkc compute queue");
}

std::uint32_t Device::timestamp_valid_bits() const noexcept {
  if (physical_.queue_families.empty()) return 0;
  return physical_.queue_families[physical_.compute_queue_family].timestampValidBits;
}

void Device::submit(const CommandBuffer& commands, const Fence& fence,
                    std::string_view purpose) const {
  const VkCommandBuffer cmd = commands.handle();
  VkSubmitInfo info{};
  info.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO;
  info.commandBufferCount = 1;
  info.pCommandBuffers = &cmd;
  // Host writes to mapped coherent memory made before this call are visible
  // to the submitted commands (the implicit host-write ordering of vkQueueSubmit).
  check(vkQueueSubmit(queue_, 1, &info, fence.handle()), "vkQueueSubmit",
        "submitting " + std::string(purpose));
}

void Device::wait_idle(std::string_view purpose) const {
  check(vkDeviceWaitIdle(handle()), "vkDeviceWaitIdle", "waiting for " + std::string(purpose));
}

}  // namespace vkc
