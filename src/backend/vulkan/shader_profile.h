#pragma once
// Per-shader device time from timestamp queries written around each
// dispatch of a call, summed until reset (for --profile). Everything is a
// no-op while profiling is off or when the queue has no timestamps. On
// lavapipe the timestamps cost about 50 µs per call, so time throughput with
// profiling off and switch it on for a few calls to see where the time goes.

#include "face_shaders.h"
#include "vk/command_buffer.h"
#include "vk/query_pool.h"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace face::vulkan {

struct ShaderTime {
  std::string shader;  // "solve.comp", ...
  std::uint64_t dispatches = 0;
  double total_ms = 0;
};

class ShaderProfile {
 public:
  ShaderProfile(const vkc::Device& device, bool enabled);

  void set_enabled(bool enabled);
  bool active() const { return enabled_ && pool_.has_value(); }
  void begin(vkc::CommandBuffer& cmd);  // resets the queries at the start of a call
  void before(vkc::CommandBuffer& cmd, shaders::Kernel kernel);
  void after(vkc::CommandBuffer& cmd);
  void collect();  // after the call's fence: adds its timestamps to the totals

  std::vector<ShaderTime> totals() const;  // shaders that ran, in kernel order
  double total_ms() const;
  void reset();

 private:
  static constexpr std::uint32_t kMaxDispatches = 8;
  const vkc::Device& device_;
  bool enabled_ = false;
  std::optional<vkc::TimestampQueryPool> pool_;  // made when first enabled; none without timestamps
  std::vector<shaders::Kernel> pending_;
  std::array<ShaderTime, shaders::kKernelCount> totals_{};
};

}  // namespace face::vulkan
