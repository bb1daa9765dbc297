#include "vk/physical_device.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <cstring>
#include <string>

#include "vk/enumerate.h"
#include "vk/error.h"
#include "vk/instance.h"

namespace vkc {
namespace {

// Higher is preferred.
int type_rank(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 4;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 3;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return 1;
    default: return 0;
  }
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::optional<std::size_t> parse_index(std::string_view s) {
  if (s.empty() || s.size() > 6) return std::nullopt;
  std::size_t value = 0;
  for (char c : s) {
    if (c < '0' || c > '9') return std::nullopt;
    value = value * 10 + static_cast<std::size_t>(c - '0');
  }
  return value;
}

std::string available(const std::vector<DeviceInfo>& devices) {
  std::string out;
  for (const DeviceInfo& d : devices) {
    if (!out.empty()) out += ", ";
    out += d.describe();
  }
  return out;
}

std::vector<VkPhysicalDevice> enumerate_handles(const Instance& instance) {
  return enumerate<VkPhysicalDevice>(
      [&](std::uint32_t* n, VkPhysicalDevice* p) {
        return vkEnumeratePhysicalDevices(instance.handle(), n, p);
      },
      "vkEnumeratePhysicalDevices", "listing Vulkan devices");
}

std::vector<VkQueueFamilyProperties> queue_families_of(VkPhysicalDevice device) {
  std::uint32_t count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(device, &count, nullptr);
  std::vector<VkQueueFamilyProperties> families(count);
  vkGetPhysicalDeviceQueueFamilyProperties(device, &count, families.data());
  return families;
}

bool has_device_extension(VkPhysicalDevice device, const char* name) {
  const auto extensions = enumerate<VkExtensionProperties>(
      [&](std::uint32_t* n, VkExtensionProperties* p) {
        return vkEnumerateDeviceExtensionProperties(device, nullptr, n, p);
      },
      "vkEnumerateDeviceExtensionProperties", "listing device extensions");
  return std::any_of(extensions.begin(), extensions.end(), [&](const VkExtensionProperties& e) {
    return std::strcmp(e.extensionName, name) == 0;
  });
}

// Fills everything but `index`; driver name/info need Vulkan 1.2 or
// VK_KHR_driver_properties.
PhysicalDevice query(const Instance& instance, VkPhysicalDevice handle) {
  PhysicalDevice pd;
  pd.handle = handle;
  vkGetPhysicalDeviceProperties(handle, &pd.properties);
  pd.api_version = std::min(instance.api_version(), pd.properties.apiVersion);
  VkPhysicalDeviceDriverProperties driver{};
  driver.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES;
  pd.subgroup.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SUBGROUP_PROPERTIES;
  const bool usable_api = pd.api_version >= VK_API_VERSION_1_1;
  const bool has_driver = usable_api && (pd.api_version >= VK_API_VERSION_1_2 ||
                                         has_device_extension(handle, "VK_KHR_driver_properties"));
  if (usable_api) {
    if (has_driver) pd.subgroup.pNext = &driver;
    VkPhysicalDeviceProperties2 properties2{};
    properties2.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2;
    properties2.pNext = &pd.subgroup;
    vkGetPhysicalDeviceProperties2(handle, &properties2);
    pd.subgroup.pNext = nullptr;
  }
  vkGetPhysicalDeviceMemoryProperties(handle, &pd.memory);
  pd.queue_families = queue_families_of(handle);
  const auto family = choose_compute_queue_family(pd.queue_families);
  pd.compute_queue_family = family.value_or(0);

  pd.info.name = pd.properties.deviceName;
  pd.info.type = pd.properties.deviceType;
  pd.info.api_version = pd.properties.apiVersion;
  pd.info.driver_name = has_driver ? driver.driverName : "";
  pd.info.driver_info = has_driver ? driver.driverInfo : "";
  pd.info.has_compute_queue = family.has_value();
  const std::uint32_t timestamp_bits =
      family ? pd.queue_families[*family].timestampValidBits : 0;
  pd.quirks = detect_quirks(pd.properties, pd.info.driver_name, timestamp_bits);
  return pd;
}

}  // namespace

const char* device_type_name(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return "discrete";
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return "integrated";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return "virtual";
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return "cpu";
    default: return "other";
  }
}

std::string version_string(std::uint32_t v) {
  return std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v)) +
         "." + std::to_string(VK_API_VERSION_PATCH(v));
}

std::string DeviceInfo::describe() const {
  std::string out = "#";
  out += std::to_string(index);
  out += " " + name + " [" + device_type_name(type) + ", Vulkan " + version_string(api_version);
  if (!driver_name.empty()) out += ", " + driver_name;
  if (!driver_info.empty()) out += " " + driver_info;
  if (!usable()) out += ", unusable: needs Vulkan 1.1 and a compute queue";
  return out + "]";
}

std::size_t choose_device(const std::vector<DeviceInfo>& devices, std::string_view selector) {
  if (devices.empty()) fail(ErrorKind::kNotFound, "no Vulkan device found");
  std::vector<std::size_t> candidates;
  if (selector.empty()) {
    for (std::size_t i = 0; i < devices.size(); ++i) {
      if (devices[i].usable()) candidates.push_back(i);
    }
    if (candidates.empty()) {
      fail(ErrorKind::kNotFound, "no usable Vulkan device found; available: " + available(devices));
    }
  } else if (const auto index = parse_index(selector)) {
    if (*index < devices.size()) candidates.push_back(*index);
  } else {
    const std::string needle = lower(selector);
    for (std::size_t i = 0; i < devices.size(); ++i) {
      if (lower(devices[i].name).find(needle) != std::string::npos) candidates.push_back(i);
    }
  }
  if (candidates.empty()) {
    fail(ErrorKind::kNotFound,
         "device '" + std::string(selector) + "' not found; available: " + available(devices));
  }
  // stable_sort keeps the lowest index first among equal ranks.
  std::stable_sort(candidates.begin(), candidates.end(), [&](std::size_t a, std::size_t b) {
    return type_rank(devices[a].type) > type_rank(devices[b].type);
  });
  const DeviceInfo& chosen = devices[candidates.front()];
  if (!chosen.usable()) {
    fail(ErrorKind::kUnsupported, "device '" + std::string(selector) + "' is not usable: " +
                                      chosen.describe());
  }
  return candidates.front();
}

std::optional<std::uint32_t> choose_compute_queue_family(
    const std::vector<VkQueueFamilyProperties>& families) {
  std::optional<std::uint32_t> best;
  int best_score = -1;
  for (std::uint32_t i = 0; i < families.size(); ++i) {
    const VkQueueFamilyProperties& f = families[i];
    if (!(f.queueFlags & VK_QUEUE_COMPUTE_BIT) || f.queueCount == 0) continue;
    const int score = (f.timestampValidBits > 0 ? 2 : 0) + ((f.queueFlags & VK_QUEUE_GRAPHICS_BIT) ? 0 : 1);
    if (score > best_score) {
      best = i;
      best_score = score;
    }
  }
  return best;
}

std::vector<DeviceInfo> list_devices(const Instance& instance) {
  std::vector<DeviceInfo> devices;
  const auto handles = enumerate_handles(instance);
  for (std::uint32_t i = 0; i < handles.size(); ++i) {
    DeviceInfo info = query(instance, handles[i]).info;
    info.index = i;
    devices.push_back(std::move(info));
  }
  return devices;
}

PhysicalDevice select_physical_device(const Instance& instance, const DeviceSelection& selection) {
  std::string selector = selection.selector;
  std::string source = "the default order (discrete > integrated > virtual > cpu)";
  if (!selector.empty()) {
    source = "selector '" + selector + "'";
  } else if (const char* env = selection.use_environment ? std::getenv(kDeviceEnvVar) : nullptr;
             env && *env) {
    selector = env;
    source = std::string(kDeviceEnvVar) + "='" + selector + "'";
  }
  const auto handles = enumerate_handles(instance);
  std::vector<PhysicalDevice> devices;
  std::vector<DeviceInfo> infos;
  for (std::uint32_t i = 0; i < handles.size(); ++i) {
    devices.push_back(query(instance, handles[i]));
    devices.back().info.index = i;
    infos.push_back(devices.back().info);
  }
  const std::size_t chosen = choose_device(infos, selector);
  PhysicalDevice& pd = devices[chosen];
  log_line(selection.log, "device: " + pd.info.describe() + " chosen by " + source + " out of " +
                              std::to_string(devices.size()) + "; compute queue family " +
                              std::to_string(pd.compute_queue_family) + ", subgroup size " +
                              std::to_string(pd.subgroup.subgroupSize) + ", quirks: " +
                              pd.quirks.describe());
  return pd;
}

}  // namespace vkc
