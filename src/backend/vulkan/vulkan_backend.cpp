#include "backend/vulkan/vulkan_backend.h"

#include "backend/vulkan/backend_state.h"
#include "face_interface.h"
#include "vk/error.h"

#include <cmath>
#include <stdexcept>

namespace face {

using shaders::Kernel;

const char* frame_layout_name(FrameLayout layout) {
  switch (layout) {
    case FrameLayout::kAuto: return "auto";
    case FrameLayout::kBytes: return "bytes";
    case FrameLayout::kPairs: return "pairs";
    case FrameLayout::kQuads: return "quads";
  }
  return "unknown";
}

void VulkanBackendOptions::Check() const {
  const bool power_of_two = (workgroup_size & (workgroup_size - 1)) == 0;
  if (workgroup_size != 0 && (!power_of_two || workgroup_size < 8 || workgroup_size > 1024))
    throw std::invalid_argument("workgroup_size must be 0 (auto) or a power of two from 8 to 1024, not " +
                                std::to_string(workgroup_size));
  if (fence_timeout.count() <= 0) throw std::invalid_argument("fence_timeout must be positive");
}

namespace vulkan {
namespace {

const VulkanBackendOptions& checked(const VulkanBackendOptions& options) {
  options.Check();
  return options;
}

std::uint32_t choose_workgroup_size(const VulkanBackendOptions& options, const vkc::Device& device) {
  const std::uint32_t wanted =
      options.workgroup_size ? options.workgroup_size : (device.quirks().is_software_rasterizer ? 8u : 128u);
  const VkPhysicalDeviceLimits& limits = device.limits();
  // block_sum.glsl keeps up to FACE_SUM_CHUNK_VEC4 vec4 per invocation in shared memory.
  const std::uint32_t most = std::min({limits.maxComputeWorkGroupSize[0], limits.maxComputeWorkGroupInvocations,
                                       limits.maxComputeSharedMemorySize / (16u * FACE_SUM_CHUNK_VEC4)});
  if (wanted > most)
    vkc::fail(vkc::ErrorKind::kUnsupported, "workgroup size " + std::to_string(wanted) + " exceeds the device's " +
                                                std::to_string(most));
  return wanted;
}

FrameLayout choose_frame_layout(const VulkanBackendOptions& options) {
  // Bytes: the smallest frames and no host work. On lavapipe pairs (half the
  // fetches, twice the bytes) and quads (a quarter of the fetches, four times
  // the bytes, built by the host) were at best 20% faster and as often slower
  // in repeated runs here; a GPU reads bytes through its texture cache anyway.
  return options.frame_layout == FrameLayout::kAuto ? FrameLayout::kBytes : options.frame_layout;
}

}  // namespace

BackendState::BackendState(std::shared_ptr<const SfiLayouts> layouts, const VulkanBackendOptions& opts)
    : options(checked(opts)),
      context(options),
      pipelines(context.device(), choose_workgroup_size(options, context.device()),
                choose_frame_layout(options)),
      streams(context, layouts),
      geometry(context, layouts),
      frames(pipelines.frame_layout()),
      sets(context.device(), pipelines, streams, geometry, frames, call, "single passes"),
      batch_sets(context.device(), pipelines, streams, geometry, frames, batch, "batches"),
      profile(context.device(), options.profile),
      // A batch: commit, the first step, 2 per iteration, statistics, finish, candidates.
      batch_profile(context.device(), options.profile, 96) {
  call.allocate(context);
  batch.allocate(context);
  vkc::log_line(options.log, "face backend: workgroup " + std::to_string(pipelines.workgroup_size()) +
                                 ", frames as " + frame_layout_name(pipelines.frame_layout()) + ", quirks " +
                                 context.device().quirks().describe());
}

BackendState::~BackendState() {
  try {
    context.device().wait_idle("the end of the Vulkan backend");
  } catch (const vkc::Error&) {
    // Lost or broken: nothing is running any more; destroy what is left.
  }
}

}  // namespace vulkan

VulkanBackend::VulkanBackend(std::shared_ptr<const SfiLayouts> layouts, const VulkanBackendOptions& options)
    : state_(std::make_unique<vulkan::BackendState>(std::move(layouts), options)) {}

VulkanBackend::~VulkanBackend() = default;

int VulkanBackend::add_stream(const TrainedFace& face) {
  state_->check_idle("adding a stream");
  const int index = state_->streams.add_stream(face);
  state_->frames.add_stream();
  return index;
}

void VulkanBackend::replace_stream(int stream, const TrainedFace& face) {
  state_->check_idle("retraining a stream");
  state_->streams.replace_stream(stream, face);
  state_->forget_candidate(stream);
}

void VulkanBackend::set_geometry(int stream, const FaceGeometry& geometry, const Camera& camera, cv::Size frame_size) {
  state_->check_idle("setting a stream's geometry");
  if (stream < 0 || stream >= state_->streams.stream_count())
    throw std::out_of_range("no stream " + std::to_string(stream) + " in the Vulkan backend");
  state_->geometry.set(stream, geometry, camera);
  state_->frames.next_buffer(state_->context, stream, frame_size);  // makes its regions now
}

cv::Mat VulkanBackend::frame_buffer(int stream, cv::Size size) {
  if (stream < 0 || stream >= state_->streams.stream_count())
    throw std::out_of_range("no stream " + std::to_string(stream) + " in the Vulkan backend");
  return state_->frames.next_buffer(state_->context, stream, size);
}

void VulkanBackend::set_frame(int stream, const cv::Mat& grey) {
  if (stream < 0 || stream >= state_->streams.stream_count())
    throw std::out_of_range("no stream " + std::to_string(stream) + " in the Vulkan backend");
  state_->frames.set(stream, grey);
}

void VulkanBackend::submit(std::span<const FrameRequest> batch, const BatchSettings& settings) {
  state_->submit_batch(batch, settings);
}

std::span<const FrameResult> VulkanBackend::collect() { return state_->collect_batch(); }

std::uint64_t VulkanBackend::submit_count() const { return state_->context.submit_count(); }

void VulkanBackend::solve(StageModel model, std::span<const int> streams, std::span<const PatchMaps* const> maps,
                          std::span<Eigen::VectorXf> deltas) {
  if (deltas.size() != streams.size()) throw std::invalid_argument("solve: one delta per stream");
  const vulkan::StageShape& shape = state_->streams.stages().at(model.stage);
  if (model.refinement && shape.models != 2)
    throw std::invalid_argument("stage " + std::to_string(model.stage) +
                                " of this backend's streams has no refinement");
  const float* out = state_->run_pass({Kernel::kSolve, model.stage, streams, maps, 1.0f, model.refinement});
  const std::size_t stride = 4 * shape.out_vec4;
  for (std::size_t i = 0; i < streams.size(); ++i)
    deltas[i] = Eigen::Map<const Eigen::VectorXf>(out + i * stride, shape.params);
}

void VulkanBackend::residual_stats(SfiKind sfi, std::span<const int> streams, std::span<const PatchMaps* const> maps,
                                   std::span<ResidualStats> stats) {
  if (stats.size() != streams.size()) throw std::invalid_argument("residual_stats: one record per stream");
  const float* out = state_->run_pass({Kernel::kStats, state_->streams.stage_of(sfi), streams, maps});
  for (std::size_t i = 0; i < streams.size(); ++i) {
    stats[i] = vulkan::stats_record(out + i * shaders::kStatsFloats);
  }
}

void VulkanBackend::update_reference(SfiKind sfi, std::span<const int> streams,
                                     std::span<const PatchMaps* const> maps, float alpha) {
  state_->run_pass({Kernel::kUpdateReference, state_->streams.stage_of(sfi), streams, maps, alpha});
}

std::vector<float> VulkanBackend::reference(int stream, SfiKind sfi) const {
  return state_->streams.download_reference(stream, sfi);
}

std::vector<WarpedSfi> VulkanBackend::warp(SfiKind sfi, std::span<const int> streams,
                                           std::span<const PatchMaps* const> maps) {
  const int stage = state_->streams.stage_of(sfi);
  const std::uint32_t pixels = state_->streams.stages()[stage].pixels;
  const float* out = state_->run_pass({Kernel::kWarp, stage, streams, maps});
  std::vector<WarpedSfi> result(streams.size());
  for (std::size_t i = 0; i < streams.size(); ++i) {
    WarpedSfi& w = result[i];
    w.x.resize(pixels);
    w.r.resize(pixels);
    w.valid.resize(pixels);
    for (std::uint32_t k = 0; k < pixels; ++k) {
      const float* t = out + 4 * (i * pixels + k);
      w.x[k] = t[0];
      w.r[k] = t[1];
      w.valid[k] = t[2] != 0.0f;
      w.valid_count += w.valid[k];
    }
  }
  return result;
}

const vkc::DeviceInfo& VulkanBackend::device() const { return state_->context.device().physical().info; }
bool VulkanBackend::validation_enabled() const { return state_->context.instance().validation_enabled(); }
std::uint64_t VulkanBackend::validation_message_count() const { return state_->context.validation_message_count(); }
std::uint32_t VulkanBackend::workgroup_size() const { return state_->pipelines.workgroup_size(); }
FrameLayout VulkanBackend::frame_layout() const { return state_->pipelines.frame_layout(); }

vulkan::ProfileReport VulkanBackend::profile() const {
  // A tracker's frames are batches; the single passes only show up in tests
  // and in the rare checks of a lost stream.
  if (!state_->batch_profile.has_frames()) return state_->profile.report();
  vulkan::ProfileReport report = state_->batch_profile.report();
  vulkan::ProfileReport single = state_->profile.report();
  for (vulkan::ShaderTimes& t : single.shaders) report.shaders.push_back(std::move(t));
  report.submits += single.submits;
  return report;
}
void VulkanBackend::reset_profile() {
  state_->profile.reset();
  state_->batch_profile.reset();
}
void VulkanBackend::set_profiling(bool on) {
  state_->profile.set_enabled(on);
  state_->batch_profile.set_enabled(on);
}
void VulkanBackend::end_profile_frame() {
  state_->profile.end_frame();
  state_->batch_profile.end_frame();
}

std::uint64_t VulkanBackend::device_bytes_per_stream() const {
  const int n = state_->streams.stream_count();
  if (n == 0) return 0;
  std::uint64_t frames = 0, tables = 0;
  for (int s = 0; s < n; ++s) frames += state_->frames.bytes(s);
  for (const vulkan::StageShape& shape : state_->streams.stages())
    tables = std::max<std::uint64_t>(tables, shape.patches * kPatchMapFloats * sizeof(float) + sizeof(shaders::FaceSlot));
  return state_->streams.bytes_per_stream() + state_->geometry.bytes_per_stream() + frames / n + tables +
         state_->geometry.directory().maps_stride * kPatchMapFloats * sizeof(float) + 2 * sizeof(shaders::FaceBatchResult);
}

std::uint64_t VulkanBackend::host_bytes_per_stream() const {
  return sizeof(cv::Mat) + 4 * sizeof(std::uint32_t);  // the frame's header and its place in the buffer
}

std::unique_ptr<VulkanBackend> make_vulkan_backend(std::shared_ptr<const SfiLayouts> layouts,
                                                   const VulkanBackendOptions& options) {
  return std::make_unique<VulkanBackend>(std::move(layouts), options);
}

const vkc::DeviceInfo* vulkan_device_of(const TrackingBackend& backend) {
  const auto* vulkan = dynamic_cast<const VulkanBackend*>(&backend);
  return vulkan ? &vulkan->device() : nullptr;
}

}  // namespace face
