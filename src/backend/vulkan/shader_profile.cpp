#include "backend/vulkan/shader_profile.h"

#include "vk/device.h"
#include "vk/error.h"

namespace face::vulkan {

ShaderProfile::ShaderProfile(const vkc::Device& device, bool enabled) : device_(device) { set_enabled(enabled); }

void ShaderProfile::set_enabled(bool enabled) {
  enabled_ = enabled;
  if (!enabled || pool_ || device_.timestamp_valid_bits() == 0) return;
  pool_.emplace(device_, 2 * kMaxDispatches, "face shader timestamps");
  if (!pool_->supported()) pool_.reset();
}

void ShaderProfile::begin(vkc::CommandBuffer& cmd) {
  pending_.clear();
  if (active()) cmd.reset_queries(*pool_);
}

void ShaderProfile::before(vkc::CommandBuffer& cmd, shaders::Kernel kernel) {
  if (!active()) return;
  if (pending_.size() >= kMaxDispatches)
    vkc::fail(vkc::ErrorKind::kInvalidArgument, "more dispatches in one call than the profiler has queries for");
  cmd.write_timestamp(*pool_, 2 * static_cast<std::uint32_t>(pending_.size()), VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT);
  pending_.push_back(kernel);
}

void ShaderProfile::after(vkc::CommandBuffer& cmd) {
  if (!active()) return;
  cmd.write_timestamp(*pool_, 2 * static_cast<std::uint32_t>(pending_.size()) - 1, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT);
}

void ShaderProfile::collect() {
  if (pending_.empty()) return;
  for (std::size_t i = 0; i < pending_.size(); ++i) {
    const auto first = static_cast<std::uint32_t>(2 * i);
    ShaderTime& t = totals_[static_cast<int>(pending_[i])];
    t.shader = shaders::kernel_name(pending_[i]);
    ++t.dispatches;
    t.total_ms += pool_->elapsed_ns(first, first + 1).value_or(0.0) * 1e-6;
  }
  pending_.clear();
}

std::vector<ShaderTime> ShaderProfile::totals() const {
  std::vector<ShaderTime> out;
  for (const ShaderTime& t : totals_)
    if (t.dispatches) out.push_back(t);
  return out;
}

double ShaderProfile::total_ms() const {
  double sum = 0;
  for (const ShaderTime& t : totals_) sum += t.total_ms;
  return sum;
}

void ShaderProfile::reset() { totals_ = {}; }

}  // namespace face::vulkan
