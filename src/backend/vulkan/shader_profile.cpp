#include "backend/vulkan/shader_profile.h"

#include "vk/device.h"
#include "vk/error.h"

#include <algorithm>
#include <utility>

namespace face::vulkan {
namespace {

struct Spread {
  double min = 0, median = 0, max = 0, total = 0;
};

// The median of an even count is the mean of the middle two.
Spread spread_of(std::vector<double> values) {
  Spread s;
  if (values.empty()) return s;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  s.min = values.front();
  s.max = values.back();
  s.median = n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
  for (double v : values) s.total += v;
  return s;
}

}  // namespace

ShaderProfile::ShaderProfile(const vkc::Device& device, bool enabled, std::uint32_t max_dispatches)
    : device_(device), max_dispatches_(max_dispatches) {
  set_enabled(enabled);
}

void ShaderProfile::set_enabled(bool enabled) {
  enabled_ = enabled;
  if (!enabled || pool_ || device_.timestamp_valid_bits() == 0) return;
  pool_.emplace(device_, 2 * max_dispatches_, "face shader timestamps");
  if (!pool_->supported()) pool_.reset();
}

void ShaderProfile::begin(vkc::CommandBuffer& cmd) {
  pending_.clear();
  if (active()) cmd.reset_queries(*pool_);
}

void ShaderProfile::before(vkc::CommandBuffer& cmd, shaders::Kernel kernel, int stage, const std::string& sfi) {
  if (!active()) return;
  if (pending_.size() >= max_dispatches_)
    vkc::fail(vkc::ErrorKind::kInvalidArgument, "more dispatches in one call than the profiler has queries for");
  // Bottom of pipe: the timestamp is written once every earlier command has completed.
  cmd.write_timestamp(*pool_, 2 * static_cast<std::uint32_t>(pending_.size()), VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT);
  pending_.push_back({{kernel, stage}, sfi});
}

void ShaderProfile::after(vkc::CommandBuffer& cmd) {
  if (!active()) return;
  const auto last = 2 * static_cast<std::uint32_t>(pending_.size()) - 1;
  cmd.write_timestamp(*pool_, last, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT);
}

void ShaderProfile::collect() {
  if (!pending_.empty()) ++current_submits_;
  for (std::size_t i = 0; i < pending_.size(); ++i) {
    const auto first = static_cast<std::uint32_t>(2 * i);
    const double ms = pool_->elapsed_ns(first, first + 1).value_or(0.0) * 1e-6;
    Series& s = series_[pending_[i].key];
    s.sfi = pending_[i].sfi;
    ++s.current_dispatches;
    s.current_ms += ms;
    current_frame_ms_ += ms;
  }
}

void ShaderProfile::end_frame() {
  if (!enabled_) return;
  for (auto& [key, s] : series_) {
    if (s.current_dispatches) s.frame_ms.push_back(s.current_ms);
    s.dispatches += s.current_dispatches;
    s.current_dispatches = 0;
    s.current_ms = 0;
  }
  frame_ms_.push_back(current_frame_ms_);
  current_frame_ms_ = 0;
  submits_ += std::exchange(current_submits_, 0);
}

ProfileReport ShaderProfile::report() const {
  ProfileReport r;
  r.frames = static_cast<int>(frame_ms_.size());
  r.submits = submits_;
  for (const auto& [key, s] : series_) {
    if (s.frame_ms.empty()) continue;
    const Spread t = spread_of(s.frame_ms);
    r.shaders.push_back({shaders::kernel_name(key.kernel), key.stage, s.sfi, s.dispatches,
                         static_cast<int>(s.frame_ms.size()), t.min, t.median, t.max, t.total});
  }
  const Spread all = spread_of(frame_ms_);
  r.frame_min_ms = all.min;
  r.frame_median_ms = all.median;
  r.frame_max_ms = all.max;
  r.total_ms = all.total;
  return r;
}

void ShaderProfile::reset() {
  series_.clear();
  submits_ = current_submits_ = 0;
  frame_ms_.clear();
  current_frame_ms_ = 0;
}

}  // namespace face::vulkan
