// A fence with a bounded wait: a wait that runs out raises
// vkc::Error(kTimeout) saying the device may be lost, instead of hanging.
#pragma once

#include <chrono>
#include <string>
#include <string_view>

#include <vulkan/vulkan.h>

namespace vkc {

class Device;

// Long enough for a big dispatch on lavapipe with one thread.
inline constexpr std::chrono::milliseconds kDefaultFenceTimeout{60'000};

class Fence {
 public:
  Fence() = default;
  Fence(const Device& device, std::string_view name, bool signaled = false);
  ~Fence();
  Fence(const Fence&) = delete;
  Fence& operator=(const Fence&) = delete;
  Fence(Fence&& other) noexcept;
  Fence& operator=(Fence&& other) noexcept;

  VkFence handle() const noexcept { return fence_; }

  // Throws kTimeout after `timeout`, kDeviceLost if the device was lost.
  void wait(std::string_view purpose, std::chrono::nanoseconds timeout = kDefaultFenceTimeout) const;
  bool is_signaled() const;
  void reset();

 private:
  void destroy() noexcept;

  VkDevice device_ = VK_NULL_HANDLE;
  VkFence fence_ = VK_NULL_HANDLE;
  std::string name_;
};

}  // namespace vkc
