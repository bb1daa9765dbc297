#pragma once
// The Vulkan compute backend: the warp, residual and r·G (eq. 10), the
// residual statistics and the reference update (eq. 11) as GLSL compute
// shaders (shaders/), for many streams per submit, on any Vulkan 1.1
// device (lavapipe in CI). The host keeps training and the per-iteration
// geometry (patch maps); G, its bias and x_ref stay on the device.
//
// Every call records one command buffer covering all of its streams,
// submits it and waits with a timeout: a lost device, a hang or running out
// of memory is a vkc::Error with a clear message, never a hang.

#include "backend/tracking_backend.h"
#include "backend/vulkan/shader_profile.h"
#include "backend/vulkan/vulkan_options.h"
#include "vk/physical_device.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace face {

namespace vulkan {
struct BackendState;
}

// The warp pass on its own, for one stream: what sfi/warp.h computes.
struct WarpedSfi {
  std::vector<float> x;              // samples, 0 where invalid
  std::vector<float> r;              // x − x_ref, 0 where invalid
  std::vector<std::uint8_t> valid;   // 1 or 0
  int valid_count = 0;
};

class VulkanBackend final : public TrackingBackend {
 public:
  // Throws vkc::Error: kNotFound "no Vulkan device found ..." without a
  // usable device (or without the one options.device names), kNotFound
  // when validation is asked for but the layer is missing.
  VulkanBackend(std::shared_ptr<const SfiLayouts> layouts, const VulkanBackendOptions& options);
  ~VulkanBackend() override;

  std::string name() const override { return "vulkan"; }
  int add_stream(const TrainedFace& face) override;
  void replace_stream(int stream, const TrainedFace& face) override;
  void set_frame(int stream, const cv::Mat& grey) override;
  void solve(int stage, std::span<const int> streams, std::span<const PatchMaps* const> maps,
             std::span<Eigen::VectorXf> deltas) override;
  void residual_stats(SfiKind sfi, std::span<const int> streams, std::span<const PatchMaps* const> maps,
                      std::span<ResidualStats> stats) override;
  void update_reference(SfiKind sfi, std::span<const int> streams, std::span<const PatchMaps* const> maps,
                        float alpha) override;
  std::vector<float> reference(int stream, SfiKind sfi) const override;

  // The warp shader alone (tests and tools): samples, residuals and masks.
  std::vector<WarpedSfi> warp(SfiKind sfi, std::span<const int> streams, std::span<const PatchMaps* const> maps);

  // Which device it runs on, and how.
  const vkc::DeviceInfo& device() const;
  bool validation_enabled() const;
  std::uint64_t validation_message_count() const;
  std::uint32_t workgroup_size() const;
  FrameLayout frame_layout() const;

  // Device time per shader, stage and frame since construction or
  // reset_profile(), while profiling is on (options.profile,
  // set_profiling); empty otherwise. The caller closes each frame with
  // end_profile_frame() (the tools: after each MultiTracker::track).
  vulkan::ProfileReport profile() const;
  void reset_profile();
  void set_profiling(bool on);
  void end_profile_frame();
  // Memory per stream: on the device (G, bias, x_ref, frame) and kept on the host.
  std::uint64_t device_bytes_per_stream() const;
  std::uint64_t host_bytes_per_stream() const;

 private:
  std::unique_ptr<vulkan::BackendState> state_;
};

// The factory the tools use (the result converts to unique_ptr<TrackingBackend>).
std::unique_ptr<VulkanBackend> make_vulkan_backend(std::shared_ptr<const SfiLayouts> layouts,
                                                   const VulkanBackendOptions& options);

// The device of `backend` when it is a VulkanBackend, else nullptr.
const vkc::DeviceInfo* vulkan_device_of(const TrackingBackend& backend);

}  // namespace face
