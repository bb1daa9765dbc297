#include "vk/fence.h"

#include <cstdint>
#include <cstdio>

#include "vk/device.h"
#include "vk/error.h"
#include "vk/testing.h"

namespace vkc {

Fence::Fence(const Device& device, std::string_view name, bool signaled) : name_(name) {
  VkFenceCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO;
  info.flags = signaled ? VK_FENCE_CREATE_SIGNALED_BIT : 0;
  fence_ = Owned::create(device.handle(), vkCreateFence, info, "vkCreateFence",
                         "creating fence '" + name_ + "'");
  device.set_name(VK_OBJECT_TYPE_FENCE, fence_.get(), name_);
}

void Fence::wait(std::string_view purpose, std::chrono::nanoseconds timeout) const {
  const auto ns = static_cast<std::uint64_t>(timeout.count() < 0 ? 0 : timeout.count());
  const VkFence fence = handle();
  VkResult result = vkWaitForFences(device(), 1, &fence, VK_TRUE, ns);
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
  const VkResult result = vkGetFenceStatus(device(), handle());
  if (result == VK_NOT_READY) return false;
  check(result, "vkGetFenceStatus", "polling fence '" + name_ + "'");
  return true;
}

void Fence::reset() {
  const VkFence fence = handle();
  check(vkResetFences(device(), 1, &fence), "vkResetFences", "resetting fence '" + name_ + "'");
}

}  // namespace vkc
