// VK_EXT_debug_utils object names and command-buffer labels. Every entry
// point is a no-op when the extension is not enabled on the instance, so
// callers name and label unconditionally.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string_view>
#include <type_traits>

#include <vulkan/vulkan.h>

namespace vkc {

// Sees every name that was set (tests check that each object is named).
using NameObserver = std::function<void(VkObjectType type, std::string_view name)>;

class DebugUtils {
 public:
  DebugUtils() = default;
  // Loads the entry points from `instance`; leaves them null when disabled.
  // Without the extension (a loader or driver that lacks it) naming and
  // labelling are skipped by design: they only help debugging tools, and no
  // result of the program depends on them.
  DebugUtils(VkInstance instance, bool extension_enabled, NameObserver on_name = {});

  bool enabled() const noexcept { return set_name_ != nullptr; }

  // A failure (only possible when out of host memory) is written to stderr
  // rather than thrown, so that constructors that name the handle they just
  // created cannot leak it.
  void set_object_name(VkDevice device, VkObjectType type, std::uint64_t handle,
                       std::string_view name) const noexcept;
  void begin_label(VkCommandBuffer cmd, std::string_view label) const;
  void end_label(VkCommandBuffer cmd) const;
  void insert_label(VkCommandBuffer cmd, std::string_view label) const;

 private:
  PFN_vkSetDebugUtilsObjectNameEXT set_name_ = nullptr;
  PFN_vkCmdBeginDebugUtilsLabelEXT begin_label_ = nullptr;
  PFN_vkCmdEndDebugUtilsLabelEXT end_label_ = nullptr;
  PFN_vkCmdInsertDebugUtilsLabelEXT insert_label_ = nullptr;
  // Shared by the copies held by the device and its command buffers.
  std::shared_ptr<const NameObserver> on_name_;
};

// Handles are pointers on 64-bit builds and uint64_t on 32-bit ones.
template <typename Handle>
std::uint64_t handle_bits(Handle handle) {
  if constexpr (sizeof(Handle) == sizeof(std::uint64_t) && !std::is_pointer_v<Handle>) {
    return static_cast<std::uint64_t>(handle);
  } else {
    return reinterpret_cast<std::uint64_t>(handle);
  }
}

}  // namespace vkc
