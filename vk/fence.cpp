#include "vk/fence.h"

#include <cstdint>
#include <cstdio>
#include <utility>

#include "vk/device.h"
#include "vk/error.h"
#include "vk/testing.h"

namespace vkc {

Fence::Fence(const Device& device, std::string_view name, bool signaled)
    : device_(device.handle()), name_(name) {
  VkFenceCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO;
  info.flags = signaled ? VK_FENCE_CREATE_SIGNALED_BIT : 0;
  check(vkCreateFence(device_, &info, nullptr, &fence_), "vkCreateFence",
        "creating fence '" + name_ + "'");
  device.set_name(VK_OBJECT_TYPE_FENCE, fence_, name_);
}

Fence::~Fence() { destroy(); }

Fence::Fence(Fence&& other) noexcept
    : device_(std::exchange(other.device_, VK_NULL_HANDLE)),
      fence_(std::exchange(other.fence_, VK_NULL_HANDLE)),
      name_(std::move(other.name_)) {}

Fence& Fence::operator=(Fence&& other) noexcept {
  if (this != &other) {
    destroy();
    device_ = std::exchange(other.device_, VK_NULL_HANDLE);
    fence_ = std::exchange(other.fence_, VK_NULL_HANDLE);
    name_ = std::move(other.name_);
  }
  return *this;
}

void Fence::destroy() noexcept {
  if (fence_ == VK_NULL_HANDLE) return;
  vkDestroyFence(device_, fence_, nullptr);
  fence_ = VK_NULL_HANDLE;
}

void Fence::wait(std::string_view purpose, std::chrono::nanoseconds timeout) const {
  const auto ns = static_cast<std::uint64_t>(timeout.count() < 0 ? 0 : timeout.count());
  VkResult result = vkWaitForFences(device_, 1, &fence_, VK_TRUE, ns);
  std::string what = "waiting on fence '" + name_ + "' for " + std::string(purpose);
  if (result == VK_SUCCESS && testing::consume_device_loss()) {
    result = VK_ERROR_DEVICE_LOST;
    what += " [injected by vkc::testing::lose_device_at_next_waits]";
  }
  if (result == VK_TIMEOUT) {
    char ms[32];
    std::snprintf(ms, sizeof ms, "%.3g", static_cast<double>(ns) / 1e6);
    throw Error(ErrorKind::kTimeout, result,
                "vkWaitForFences timed out after " + std::string(ms) + " ms while " + what +
                    "; the device may be lost or the work hung (was it submitted?)");
  }
  check(result, "vkWaitForFences", what);
}

bool Fence::is_signaled() const {
  const VkResult result = vkGetFenceStatus(device_, fence_);
  if (result == VK_NOT_READY) return false;
  check(result, "vkGetFenceStatus", "polling fence '" + name_ + "'");
  return true;
}

void Fence::reset() {
  check(vkResetFences(device_, 1, &fence_), "vkResetFences", "resetting fence '" + name_ + "'");
}

}  // namespace vkc
