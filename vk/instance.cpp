#include "vk/instance.h"

#include <algorithm>
#include <cstring>
#include <string>
#include <utility>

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

}  // namespace

Instance::Instance(const InstanceOptions& options) : state_(std::make_unique<MessengerState>()) {
  state_->on_message = options.on_message;
  state_->log = options.log;

  std::uint32_t loader_version = VK_API_VERSION_1_0;
  check(vkEnumerateInstanceVersion(&loader_version), "vkEnumerateInstanceVersion",
        "querying the Vulkan loader version");
  if (loader_version < VK_API_VERSION_1_1) {
    fail(ErrorKind::kNotFound,
         "the Vulkan loader supports only " + version_string(loader_version) + "; 1.1 is required");
  }
  api_version_ = std::min<std::uint32_t>(loader_version, VK_API_VERSION_1_3);

  std::vector<const char*> layers;
  if (options.validation != Validation::kOff) {
    if (validation_layer_installed()) {
      layers.push_back(kValidationLayerName);
    } else if (options.validation == Validation::kRequired) {
      fail(ErrorKind::kNotFound, std::string("validation layer ") + kValidationLayerName +
                                     " is required but not installed (Debian/Ubuntu: "
                                     "vulkan-validationlayers)");
    } else {
      log_line(options.log, std::string("warning: ") + kValidationLayerName +
                                " not installed; running without validation");
    }
  }
  validation_enabled_ = !layers.empty();

  auto extensions = instance_extensions(nullptr);
  if (validation_enabled_) {
    const auto layer_extensions = instance_extensions(kValidationLayerName);
    extensions.insert(extensions.end(), layer_extensions.begin(), layer_extensions.end());
  }
  std::vector<const char*> enabled;
  const bool debug_utils = has_extension(extensions, VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  if (debug_utils) enabled.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  VkInstanceCreateFlags flags = 0;
  if (has_extension(extensions, VK_KHR_PORTABILITY_ENUMERATION_EXTENSION_NAME)) {
    // Lets MoltenVK-style portability drivers be listed at all.
    enabled.push_back(VK_KHR_PORTABILITY_ENUMERATION_EXTENSION_NAME);
    flags |= VK_INSTANCE_CREATE_ENUMERATE_PORTABILITY_BIT_KHR;
  }
  const bool sync_validation = validation_enabled_ && options.synchronization_validation &&
                               has_extension(extensions, VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME);
  if (sync_validation) enabled.push_back(VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME);

  VkDebugUtilsMessengerCreateInfoEXT messenger_info{};
  messenger_info.sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT;
  messenger_info.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                                   VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  messenger_info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                               VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                               VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  messenger_info.pfnUserCallback = &Instance::on_debug_message;
  messenger_info.pUserData = state_.get();

  const VkValidationFeatureEnableEXT sync_feature =
      VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT;
  VkValidationFeaturesEXT features{};
  features.sType = VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT;
  features.enabledValidationFeatureCount = 1;
  features.pEnabledValidationFeatures = &sync_feature;

  VkApplicationInfo app{};
  app.sType = VK_STRUCTURE_TYPE_APPLICATION_INFO;
  app.pApplicationName = options.application_name.c_str();
  app.pEngineName = "vkc";
  app.apiVersion = api_version_;

  VkInstanceCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO;
  info.flags = flags;
  info.pApplicationInfo = &app;
  info.enabledLayerCount = static_cast<std::uint32_t>(layers.size());
  info.ppEnabledLayerNames = layers.data();
  info.enabledExtensionCount = static_cast<std::uint32_t>(enabled.size());
  info.ppEnabledExtensionNames = enabled.data();
  // Chained so that messages raised inside vkCreateInstance/vkDestroyInstance
  // are seen too; without the loader's general chatter there ("Found no
  // drivers!"), which the error raised below already says in words.
  VkDebugUtilsMessengerCreateInfoEXT creation_messenger = messenger_info;
  creation_messenger.messageType &= ~static_cast<VkDebugUtilsMessageTypeFlagsEXT>(
      VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT);
  if (debug_utils) {
    info.pNext = &creation_messenger;
    if (sync_validation) creation_messenger.pNext = &features;
  }
  const VkResult created = vkCreateInstance(&info, nullptr, &instance_);
  if (created == VK_ERROR_INCOMPATIBLE_DRIVER) {
    throw Error(ErrorKind::kNotFound, created,
                describe_failure(created, "vkCreateInstance", "creating the Vulkan instance") +
                    ": no Vulkan driver found (lavapipe: mesa-vulkan-drivers)");
  }
  check(created, "vkCreateInstance", "creating the Vulkan " + version_string(api_version_) + " instance");

  debug_utils_ = DebugUtils(instance_, debug_utils, options.on_object_name);
  if (debug_utils) {
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
    if (!create) {
      destroy();
      fail(ErrorKind::kNotFound, "vkCreateDebugUtilsMessengerEXT is missing despite VK_EXT_debug_utils");
    }
    messenger_info.pNext = nullptr;
    const VkResult r = create(instance_, &messenger_info, nullptr, &messenger_);
    if (r != VK_SUCCESS) destroy();
    check(r, "vkCreateDebugUtilsMessengerEXT", "creating the validation message hook");
  }
  log_line(options.log, "instance: Vulkan " + version_string(api_version_) + ", validation " +
                            (validation_enabled_ ? "on" : "off") +
                            (sync_validation ? " (+synchronization)" : "") + ", debug utils " +
                            (debug_utils ? "on" : "off"));
}

Instance::~Instance() { destroy(); }

Instance::Instance(Instance&& other) noexcept
    : instance_(std::exchange(other.instance_, VK_NULL_HANDLE)),
      messenger_(std::exchange(other.messenger_, VK_NULL_HANDLE)),
      api_version_(other.api_version_),
      validation_enabled_(other.validation_enabled_),
      debug_utils_(std::exchange(other.debug_utils_, DebugUtils())),
      state_(std::move(other.state_)) {}

Instance& Instance::operator=(Instance&& other) noexcept {
  if (this != &other) {
    destroy();
    instance_ = std::exchange(other.instance_, VK_NULL_HANDLE);
    messenger_ = std::exchange(other.messenger_, VK_NULL_HANDLE);
    api_version_ = other.api_version_;
    validation_enabled_ = other.validation_enabled_;
    debug_utils_ = std::exchange(other.debug_utils_, DebugUtils());
    state_ = std::move(other.state_);
  }
  return *this;
}

void Instance::destroy() noexcept {
  if (messenger_ != VK_NULL_HANDLE) {
    auto destroy_messenger = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
    if (destroy_messenger) destroy_messenger(instance_, messenger_, nullptr);
    messenger_ = VK_NULL_HANDLE;
  }
  if (instance_ != VK_NULL_HANDLE) {
    vkDestroyInstance(instance_, nullptr);
    instance_ = VK_NULL_HANDLE;
  }
}

std::uint64_t Instance::message_count() const noexcept {
  return state_ ? state_->count.load() : 0;
}

const LogSink& Instance::log() const noexcept {
  static const LogSink kStderr;
  return state_ ? state_->log : kStderr;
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
