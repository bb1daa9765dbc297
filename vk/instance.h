// The Vulkan instance: API 1.1 or newer, optional Khronos validation layer
// and a VK_EXT_debug_utils messenger that forwards every warning and error
// message to a caller-supplied hook (tests fail on any of them).
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "vk/debug_utils.h"
#include "vk/log.h"

namespace vkc {

inline constexpr const char* kValidationLayerName = "VK_LAYER_KHRONOS_validation";

struct ValidationMessage {
  VkDebugUtilsMessageSeverityFlagBitsEXT severity;
  VkDebugUtilsMessageTypeFlagsEXT types;
  std::string id_name;  // e.g. "VUID-vkCmdDispatch-None-02697" or "SYNC-HAZARD-READ-AFTER-WRITE".
  std::string text;
};

enum class Validation {
  kOff,          // No layer (release runs).
  kIfAvailable,  // Layer when installed, otherwise a logged warning.
  kRequired,     // Layer or vkc::Error(kNotFound) (tests).
};

struct InstanceOptions {
  std::string application_name = "cca";
  Validation validation = Validation::kOff;
  // Also enable the layer's synchronization validation (catches missing barriers; slower).
  bool synchronization_validation = false;
  // Called for each warning or error message, from whichever thread raised it.
  std::function<void(const ValidationMessage&)> on_message;
  LogSink log;  // Where the layer choice is reported; stderr when empty.
  // Called with every debug-utils object name that was set (tests); never without the extension.
  NameObserver on_object_name;
};

class Instance {
 public:
  Instance() = default;
  explicit Instance(const InstanceOptions& options);
  ~Instance();
  Instance(const Instance&) = delete;
  Instance& operator=(const Instance&) = delete;
  Instance(Instance&& other) noexcept;
  Instance& operator=(Instance&& other) noexcept;

  VkInstance handle() const noexcept { return instance_; }
  std::uint32_t api_version() const noexcept { return api_version_; }
  bool validation_enabled() const noexcept { return validation_enabled_; }
  const DebugUtils& debug_utils() const noexcept { return debug_utils_; }
  // Warnings and errors seen by the messenger so far (0 without debug utils).
  std::uint64_t message_count() const noexcept;
  const LogSink& log() const noexcept;

 private:
  struct MessengerState {
    std::function<void(const ValidationMessage&)> on_message;
    std::atomic<std::uint64_t> count{0};
    LogSink log;
  };
  static VKAPI_ATTR VkBool32 VKAPI_CALL on_debug_message(
      VkDebugUtilsMessageSeverityFlagBitsEXT severity, VkDebugUtilsMessageTypeFlagsEXT types,
      const VkDebugUtilsMessengerCallbackDataEXT* data, void* user_data);
  void destroy() noexcept;

  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  std::uint32_t api_version_ = 0;
  bool validation_enabled_ = false;
  DebugUtils debug_utils_;
  // On the heap so that the messenger's user-data pointer survives moves;
  // released only after vkDestroyInstance, whose messages it still receives.
  std::unique_ptr<MessengerState> state_;
};

}  // namespace vkc
