#include "vk/quirks.h"

#include <cstdint>

namespace vkc {
namespace {

bool contains(const std::string& haystack, const char* needle) {
  return haystack.find(needle) != std::string::npos;
}

}  // namespace

Quirks detect_quirks(const VkPhysicalDeviceProperties& properties, const std::string& driver_name,
                     std::uint32_t compute_timestamp_valid_bits) {
  const std::string name = properties.deviceName;
  Quirks quirks;
  quirks.is_software_rasterizer = properties.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU ||
                                  contains(name, "llvmpipe") || contains(name, "SwiftShader") ||
                                  contains(driver_name, "llvmpipe");
  quirks.no_compute_timestamps = compute_timestamp_valid_bits == 0;
  quirks.is_virtual_gpu = properties.deviceType == VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU;
  return quirks;
}

std::string Quirks::describe() const {
  std::string out;
  auto add = [&](bool flag, const char* label) {
    if (!flag) return;
    if (!out.empty()) out += ' ';
    out += label;
  };
  add(is_software_rasterizer, "software-rasterizer");
  add(no_compute_timestamps, "no-compute-timestamps");
  add(is_virtual_gpu, "virtual-gpu");
  return out.empty() ? "none" : out;
}

}  // namespace vkc
