// A fence with a bounded wait: a wait that runs out raises
// vkc::Error(kTimeout) saying the device may be lost, instead of hanging.
#pragma once

#include <chrono>
#include <string>
#include <string_view>

#include <vulkan/vulkan.h>

#include "vk/owner.h"

namespace vkc {

class Device;

// Long enough for a big dispatch on lavapipe with one thread.
inline constexpr std::chrono::milliseconds kDefaultFenceTimeout{60'000};

class Fence {
 public:
  Fence() = default;
  Fence(const Device& device, std::string_view name, bool signaled = false);

  VkFence handle() const noexcept { return fence_.get(); }

  // Throws kTimeout after `timeout`, kDeviceLost if the device was lost.
  void wait(std::string_view purpose, std::chrono::nanoseconds timeout = kDefaultFenceTimeout) const;
  bool is_signaled() const;
  void reset();

 private:
  using Owned = Owner<VkFence, VkDevice, DestroyWith<vkDestroyFence>>;
  VkDevice device() const noexcept { return fence_.parent(); }

  Owned fence_;
  std::string name_;
};

}  // namespace vkc
