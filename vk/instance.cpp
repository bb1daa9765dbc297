#include "vk/instance.h"

#include <algorithm>
#include <cstring>
#include <string>

#include "vk/enumerate.h"
#include "vk/error.h"
#include "vk/physical_device.h"

namespace vkc {
namespace {

bool has_extension(const std::vector<VkExtensionProperties>& extensions, const char* name) {
  return std::any_of(extensions.begin(), extensions.end(), [&](const VkExtensionProperties& e) {
    return std::strcmp(e.extensionName, name) == 0;
  });
}

std::vector<VkExtensionProperties> instance_extensions(const char* layer) {
  return enumerate<VkExtensionProperties>(
      [&](std::uint32_t* n, VkExtensionProperties* p) {
        return vkEnumerateInstanceExtensionProperties(layer, n, p);
      },
      "vkEnumerateInstanceExtensionProperties",
      layer ? "listing the extensions of the validation layer" : "listing instance extensions");
}

bool validation_layer_installed() {
  const auto layers = enumerate<VkLayerProperties>(
      [](std::uint32_t* n, VkLayerProperties* p) { return vkEnumerateInstanceLayerProperties(n, p); },
      "vkEnumerateInstanceLayerProperties", "looking for the validation layer");
  return std::any_of(layers.begin(), layers.end(), [](const VkLayerProperties& l) {
    return std::strcmp(l.layerName, kValidationLayerName) == 0;
  });
}

// The loader's version, capped at 1.3; 1.1 at least or vkc::Error(kNotFound).
std::uint32_t choose_api_version() {
  std::uint32_t loader_version = VK_API_VERSION_1_0;
  check(vkEnumerateInstanceVersion(&loader_version), "vkEnumerateInstanceVersion",
        "querying the Vulkan loader version");
  if (loader_version < VK_API_VERSION_1_1) {
    fail(ErrorKind::kNotFound,
         "the Vulkan loader supports only " + version_string(loader_version) + "; 1.1 is required");
  }
  return std::min<std::uint32_t>(loader_version, VK_API_VERSION_1_3);
}

// The validation layer when asked for and installed (empty otherwise).
std::vector<const char*> choose_layers(const InstanceOptions& options) {
  if (options.validation == Validation::kOff) return {};
  if (validation_layer_installed()) return {kValidationLayerName};
  if (options.validation == Validation::kRequired) {
    fail(ErrorKind::kNotFound, std::string("validation layer ") + kValidationLayerName +
                                   " is required but not installed (Debian/Ubuntu: "
                                   "vulkan-validationlayers)");
  }
  log_line(options.log, std::string("warning: ") + kValidationLayerName +
                            " not installed; running without validation");
  return {};
}

// Debug utils, portability enumeration and validation features, each when
// the loader (or the enabled layer) offers it.
Instance::Extensions choose_extensions(bool validation_enabled, bool want_sync_validation) {
  auto available = instance_extensions(nullptr);
  if (validation_enabled) {
    const auto layer_extensions = instance_extensions(kValidationLayerName);
    available.insert(available.end(), layer_extensions.begin(), layer_extensions.end());
  }
  Instance::Extensions out;
  out.debug_utils = has_extension(available, VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  if (out.debug_utils) out.enabled.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  if (has_extension(available, VK_KHR_PORTABILITY_ENUMERATION_EXTENSION_NAME)) {
    // Lets MoltenVK-style portability drivers be listed at all.
    out.enabled.push_back(VK_KHR_PORTABILITY_ENUMERATION_EXTENSION_NAME);
    out.flags |= VK_INSTANCE_CREATE_ENUMERATE_PORTABILITY_BIT_KHR;
  }
  out.sync_validation = validation_enabled && want_sync_validation &&
                        has_extension(available, VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME);
  if (out.sync_validation) out.enabled.push_back(VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME);
  return out;
}

// Warnings and errors of every type, to `callback` with `user_data`.
VkDebugUtilsMessengerCreateInfoEXT messenger_info(PFN_vkDebugUtilsMessengerCallbackEXT callback,
                                                  void* user_data) {
  VkDebugUtilsMessengerCreateInfoEXT info{};
  info.sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT;
  info.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                         VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  info.pfnUserCallback = callback;
  info.pUserData = user_data;
  return info;
}

}  // namespace

Instance::Instance(const InstanceOptions& options) : live_(std::make_unique<Live>()) {
  live_->state.on_message = options.on_message;
  live_->state.log = options.log;
  live_->api_version = choose_api_version();
  const std::vector<const char*> layers = choose_layers(options);
  live_->validation_enabled = !layers.empty();
  const Extensions extensions =
      choose_extensions(live_->validation_enabled, options.synchronization_validation);
  const VkDebugUtilsMessengerCreateInfoEXT messages =
      messenger_info(&Instance::on_debug_message, &live_->state);

  live_->instance = create_instance(options.application_name, live_->api_version, layers,
                                    extensions, messages);
  const VkInstance instance = live_->instance.get();

  live_->debug_utils = DebugUtils(instance, extensions.debug_utils, options.on_object_name);
  if (extensions.debug_utils) live_->messenger = create_messenger(instance, messages);
  log_line(options.log, "instance: Vulkan " + version_string(live_->api_version) + ", validation " +
                            (live_->validation_enabled ? "on" : "off") +
                            (extensions.sync_validation ? " (+synchronization)" : "") +
                            ", debug utils " + (extensions.debug_utils ? "on" : "off"));
}

Instance::InstanceOwner Instance::create_instance(
    const std::string& application_name, std::uint32_t api_version,
    const std::vector<const char*>& layers, const Extensions& extensions,
    const VkDebugUtilsMessengerCreateInfoEXT& messages) {
  VkApplicationInfo app{};
  app.sType = VK_STRUCTURE_TYPE_APPLICATION_INFO;
  app.pApplicationName = application_name.c_str();
  app.pEngineName = "vkc";
  app.apiVersion = api_version;

  VkInstanceCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO;
  info.flags = extensions.flags;
  info.pApplicationInfo = &app;
  info.enabledLayerCount = static_cast<std::uint32_t>(layers.size());
  info.ppEnabledLayerNames = layers.data();
  info.enabledExtensionCount = static_cast<std::uint32_t>(extensions.enabled.size());
  info.ppEnabledExtensionNames = extensions.enabled.data();
  // Chained so that messages raised inside vkCreateInstance/vkDestroyInstance
  // are seen too; without the loader's general chatter there ("Found no
  // drivers!"), which the error raised below already says in words.
  VkDebugUtilsMessengerCreateInfoEXT creation_messages = messages;
  creation_messages.messageType &= ~static_cast<VkDebugUtilsMessageTypeFlagsEXT>(
      VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT);
  const VkValidationFeatureEnableEXT sync_feature =
      VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT;
  VkValidationFeaturesEXT features{};
  features.sType = VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT;
  features.enabledValidationFeatureCount = 1;
  features.pEnabledValidationFeatures = &sync_feature;
  if (extensions.debug_utils) {
    info.pNext = &creation_messages;
    if (extensions.sync_validation) creation_messages.pNext = &features;
  }
  VkInstance instance = VK_NULL_HANDLE;
  const VkResult created = vkCreateInstance(&info, nullptr, &instance);
  if (created == VK_ERROR_INCOMPATIBLE_DRIVER) {
    throw Error(ErrorKind::kNotFound, created,
                describe_failure(created, "vkCreateInstance", "creating the Vulkan instance") +
                    ": no Vulkan driver found (lavapipe: mesa-vulkan-drivers)");
  }
  check(created, "vkCreateInstance", "creating the Vulkan " + version_string(api_version) + " instance");
  return {{}, instance};
}

Instance::MessengerOwner Instance::create_messenger(
    VkInstance instance, const VkDebugUtilsMessengerCreateInfoEXT& info) {
  auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
      vkGetInstanceProcAddr(instance, "vkCreateDebugUtilsMessengerEXT"));
  if (!create) {
    fail(ErrorKind::kNotFound, "vkCreateDebugUtilsMessengerEXT is missing despite VK_EXT_debug_utils");
  }
  return MessengerOwner::create(instance, create, info, "vkCreateDebugUtilsMessengerEXT", "creating the validation message hook");
}

void Instance::DestroyMessenger::operator()(VkInstance instance,
                                            VkDebugUtilsMessengerEXT messenger) const noexcept {
  auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
      vkGetInstanceProcAddr(instance, "vkDestroyDebugUtilsMessengerEXT"));
  if (destroy) destroy(instance, messenger, nullptr);
}

const DebugUtils& Instance::debug_utils() const noexcept {
  static const DebugUtils kNone;
  return live_ ? live_->debug_utils : kNone;
}

std::uint64_t Instance::message_count() const noexcept {
  return live_ ? live_->state.count.load() : 0;
}

const LogSink& Instance::log() const noexcept {
  static const LogSink kStderr;
  return live_ ? live_->state.log : kStderr;
}

VKAPI_ATTR VkBool32 VKAPI_CALL Instance::on_debug_message(
    VkDebugUtilsMessageSeverityFlagBitsEXT severity, VkDebugUtilsMessageTypeFlagsEXT types,
    const VkDebugUtilsMessengerCallbackDataEXT* data, void* user_data) {
  auto* state = static_cast<MessengerState*>(user_data);
  state->count.fetch_add(1);
  try {
    ValidationMessage message{severity, types, "", ""};
    if (data && data->pMessageIdName) message.id_name = data->pMessageIdName;
    if (data && data->pMessage) message.text = data->pMessage;
    if (state->on_message) {
      state->on_message(message);
    } else {
      const char* level =
          (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) ? "error" : "warning";
      log_line(state->log, std::string("validation ") + level + ": " + message.text);
    }
  } catch (...) {
    // Exceptions must not cross the driver; the count above still records it.
  }
  return VK_FALSE;  // Never abort the call that raised the message.
}

}  // namespace vkc
