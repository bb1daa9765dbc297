// Driver quirks, all in one place, each flag with a one-line reason.
// Detected from the physical device's properties; shaders and backends ask
// these flags instead of testing driver names themselves.
#pragma once

#include <cstdint>
#include <string>

#include <vulkan/vulkan.h>

namespace vkc {

struct Quirks {
  // llvmpipe/lavapipe (or SwiftShader) runs shaders on CPU threads: per-lane
  // SSBO loads are slow there, texelFetch on uniform texel buffers is much
  // faster, so prefer texel buffers for per-lane gathers.
  bool is_software_rasterizer = false;
  // timestampValidBits == 0 on the compute queue: timestamps read as
  // "unavailable" instead of garbage.
  bool no_compute_timestamps = false;
  // Driver reports itself as a virtual GPU (VM passthrough): timings and
  // memory sizes are those of the host, not of what we can actually use.
  bool is_virtual_gpu = false;

  std::string describe() const;  // e.g. "software-rasterizer no-compute-timestamps"; "none".
};

// `driver_name` is VkPhysicalDeviceDriverProperties::driverName ("" if unknown).
Quirks detect_quirks(const VkPhysicalDeviceProperties& properties, const std::string& driver_name,
                     std::uint32_t compute_timestamp_valid_bits);

}  // namespace vkc
