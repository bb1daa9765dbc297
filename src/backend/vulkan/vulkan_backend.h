#pragma once
// The Vulkan compute backend: whole frames of many streams per submit
// (posing the mesh, the patch maps, the warp, residual and r·G of eq. 10 and
// the update of b, for every iteration, then the residual statistics and
// the candidate reference update of eq. 11) as GLSL compute shaders
// (shaders/), on any Vulkan 1.1 device (lavapipe in CI). The host keeps
// training; G, its bias, x_ref and the meshes stay on the device.
//
// A batch is one command buffer, recorded once and submitted again while
// its shape (stream count, iterations, α, profiling) stays the same; the
// single passes record their own. Every wait has a timeout: a lost device,
// a hang or running out of memory is a vkc::Error with a clear message,
// never a hang.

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
  using TrackingBackend::add_stream;  // and with its geometry
  int add_stream(const TrainedFace& face) override;
  void replace_stream(int stream, const TrainedFace& face) override;
  void set_frame(int stream, const cv::Mat& grey) override;
  void solve(StageModel model, std::span<const int> streams, std::span<const PatchMaps* const> maps,
             std::span<Eigen::VectorXf> deltas) override;
  void residual_stats(SfiKind sfi, std::span<const int> streams, std::span<const PatchMaps* const> maps,
                      std::span<ResidualStats> stats) override;
  void update_reference(SfiKind sfi, std::span<const int> streams, std::span<const PatchMaps* const> maps,
                        float alpha) override;
  std::vector<float> reference(int stream, SfiKind sfi) const override;
  void set_geometry(int stream, const FaceGeometry& geometry, const Camera& camera, cv::Size frame_size) override;
  // Mapped memory the batch reads in place (bytes frame layout).
  cv::Mat frame_buffer(int stream, cv::Size size) override;
  // One vkQueueSubmit for the whole batch; returns without waiting.
  void submit(std::span<const FrameRequest> batch, const BatchSettings& settings) override;
  std::span<const FrameResult> collect() override;
  // vkQueueSubmit calls so far (batches, single passes, uploads).
  std::uint64_t submit_count() const;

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
