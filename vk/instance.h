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
#include "vk/owner.h"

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

  VkInstance handle() const noexcept { return live_ ? live_->instance.get() : VK_NULL_HANDLE; }
  std::uint32_t api_version() const noexcept { return live_ ? live_->api_version : 0; }
  bool validation_enabled() const noexcept { return live_ && live_->validation_enabled; }
  const DebugUtils& debug_utils() const noexcept;
  // Warnings and errors seen by the messenger so far (0 without debug utils).
  std::uint64_t message_count() const noexcept;
  const LogSink& log() const noexcept;

  // The instance extensions chosen from what the loader and layer offer.
  struct Extensions {
    std::vector<const char*> enabled;
    VkInstanceCreateFlags flags = 0;
    bool debug_utils = false;
    bool sync_validation = false;
  };

 private:
  struct MessengerState {
    std::function<void(const ValidationMessage&)> on_message;
    std::atomic<std::uint64_t> count{0};
    LogSink log;
  };
  static VKAPI_ATTR VkBool32 VKAPI_CALL on_debug_message(
      VkDebugUtilsMessageSeverityFlagBitsEXT severity, VkDebugUtilsMessageTypeFlagsEXT types,
      const VkDebugUtilsMessengerCallbackDataEXT* data, void* user_data);

  struct DestroyInstance {
    void operator()(NoParent, VkInstance instance) const noexcept { vkDestroyInstance(instance, nullptr); }
  };
  struct DestroyMessenger {
    void operator()(VkInstance instance, VkDebugUtilsMessengerEXT messenger) const noexcept;
  };
  using InstanceOwner = Owner<VkInstance, NoParent, DestroyInstance>;
  using MessengerOwner = Owner<VkDebugUtilsMessengerEXT, VkInstance, DestroyMessenger>;
  static InstanceOwner create_instance(const std::string& application_name,
                                       std::uint32_t api_version,
                                       const std::vector<const char*>& layers,
                                       const Extensions& extensions,
                                       const VkDebugUtilsMessengerCreateInfoEXT& messages);
  static MessengerOwner create_messenger(VkInstance instance,
                                         const VkDebugUtilsMessengerCreateInfoEXT& info);
  // What lives and dies with the VkInstance, declared in the reverse of the
  // order it must go in: the messenger before the instance (its child), the
  // state after it (vkDestroyInstance still reports through it). On the heap,
  // so that the messenger's user-data pointer survives moves of the Instance
  // and a move-assignment drops the old one whole, in that order.
  struct Live {
    MessengerState state;
    InstanceOwner instance;
    MessengerOwner messenger;
    std::uint32_t api_version = 0;
    bool validation_enabled = false;
    DebugUtils debug_utils;
  };
  std::unique_ptr<Live> live_;
};

}  // namespace vkc
