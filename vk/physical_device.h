// Listing and explicit, logged choice of the physical device.
//
// Default order: discrete > integrated > virtual > CPU (ties: lowest index).
// Override with DeviceSelection::selector (a command-line flag) or, when
// that is empty, the CCA_VK_DEVICE environment variable. A selector is a
// device index ("1") or a case-insensitive substring of its name
// ("llvmpipe"). Only devices with Vulkan >= 1.1 and a compute queue count.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <vulkan/vulkan.h>

#include "vk/log.h"
#include "vk/quirks.h"

namespace vkc {

class Instance;

inline constexpr const char* kDeviceEnvVar = "CCA_VK_DEVICE";

struct DeviceInfo {
  std::uint32_t index = 0;  // Position in vkEnumeratePhysicalDevices order.
  std::string name;
  VkPhysicalDeviceType type = VK_PHYSICAL_DEVICE_TYPE_OTHER;
  std::uint32_t api_version = 0;
  std::string driver_name;  // e.g. "llvmpipe"; "" when the driver does not say.
  std::string driver_info;  // e.g. "Mesa 22.3.6 (LLVM 15.0.6)".
  bool has_compute_queue = false;

  bool usable() const noexcept { return has_compute_queue && api_version >= VK_API_VERSION_1_1; }
  // "#0 llvmpipe (LLVM 15.0.6, 256 bits) [cpu, Vulkan 1.3.230, llvmpipe Mesa 22.3.6 ...]".
  std::string describe() const;
};

const char* device_type_name(VkPhysicalDeviceType type);  // "discrete", "cpu", ...
std::string version_string(std::uint32_t version);        // "1.3.230"

struct DeviceSelection {
  std::string selector;          // Empty: environment, then default order.
  bool use_environment = true;   // Consult CCA_VK_DEVICE when `selector` is empty.
  LogSink log;                   // Receives the "device: ... chosen by ..." line.
};

// The pure part of the choice, testable without a GPU: index into `devices`.
// Throws vkc::Error(kNotFound): "no Vulkan device found" or
// "device 'X' not found; available: #0 ..., #1 ...".
std::size_t choose_device(const std::vector<DeviceInfo>& devices, std::string_view selector);

// A physical device is not created or destroyed by us, so this is a plain
// copyable value: the handle plus what we queried about it.
struct PhysicalDevice {
  VkPhysicalDevice handle = VK_NULL_HANDLE;
  DeviceInfo info;
  std::uint32_t api_version = 0;  // min(instance, device): what we may use.
  VkPhysicalDeviceProperties properties{};
  VkPhysicalDeviceMemoryProperties memory{};
  VkPhysicalDeviceSubgroupProperties subgroup{};
  std::vector<VkQueueFamilyProperties> queue_families;
  std::uint32_t compute_queue_family = 0;  // See choose_compute_queue_family().
  Quirks quirks;
};

std::vector<DeviceInfo> list_devices(const Instance& instance);

// Lists, chooses (see above), logs the choice and queries the chosen device.
PhysicalDevice select_physical_device(const Instance& instance,
                                      const DeviceSelection& selection = {});

// Prefers a family with timestamps, then a compute-only (async) family.
std::optional<std::uint32_t> choose_compute_queue_family(
    const std::vector<VkQueueFamilyProperties>& families);

}  // namespace vkc
