// The logical device with one compute queue (family chosen by
// choose_compute_queue_family). Every other vkc object is created from a
// Device and must be destroyed before it: declare the Device first.
#pragma once

#include <chrono>
#include <cstdint>
#include <string_view>

#include <vulkan/vulkan.h>

#include "vk/debug_utils.h"
#include "vk/owner.h"
#include "vk/physical_device.h"

namespace vkc {

class CommandBuffer;
class Fence;
class Instance;

class Device {
 public:
  Device() = default;
  Device(const Instance& instance, const PhysicalDevice& physical);

  VkDevice handle() const noexcept { return device_.get(); }
  VkQueue queue() const noexcept { return device_ ? queue_ : VK_NULL_HANDLE; }
  std::uint32_t queue_family() const noexcept { return physical_.compute_queue_family; }
  const PhysicalDevice& physical() const noexcept { return physical_; }
  const VkPhysicalDeviceLimits& limits() const noexcept { return physical_.properties.limits; }
  const Quirks& quirks() const noexcept { return physical_.quirks; }
  const DebugUtils& debug_utils() const noexcept { return debug_utils_; }
  std::uint32_t timestamp_valid_bits() const noexcept;

  // Gives the object a debug-utils name (shown by validation messages and
  // capture tools); no-op without the extension.
  template <typename Handle>
  void set_name(VkObjectType type, Handle handle, std::string_view name) const noexcept {
    debug_utils_.set_object_name(device_.get(), type, handle_bits(handle), name);
  }

  // Submits one recorded command buffer to the compute queue; `fence` is
  // signalled when it completes.
  void submit(const CommandBuffer& commands, const Fence& fence, std::string_view purpose) const;
  void wait_idle(std::string_view purpose) const;

 private:
  struct Destroy {
    void operator()(NoParent, VkDevice device) const noexcept {
      // Objects still executing would be destroyed under the GPU's feet; the
      // result is ignored because a destructor has nobody to report to.
      (void)vkDeviceWaitIdle(device);
      vkDestroyDevice(device, nullptr);
    }
  };
  Owner<VkDevice, NoParent, Destroy> device_;
  VkQueue queue_ = VK_NULL_HANDLE;
  PhysicalDevice physical_;
  DebugUtils debug_utils_;
};

}  // namespace vkc
