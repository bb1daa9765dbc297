#pragma once
// Everything a VulkanBackend owns, in construction order (destroyed in
// reverse, the device last), and the per-iteration host step run_pass().

#include "backend/vulkan/binding_sets.h"
#include "backend/vulkan/call_buffers.h"
#include "backend/vulkan/face_pipelines.h"
#include "backend/vulkan/frame_store.h"
#include "backend/vulkan/resident_streams.h"
#include "backend/vulkan/shader_profile.h"
#include "backend/vulkan/stream_geometry.h"
#include "backend/vulkan/vulkan_context.h"
#include "backend/tracking_backend.h"
#include "sfi/patch_maps.h"

#include <optional>
#include <span>
#include <vector>

namespace face::vulkan {

// One call of a pass over several streams.
struct PassRequest {
  shaders::Kernel kernel;  // kSolve, kStats, kUpdateReference or kWarp
  int stage = 0;           // whose descriptor set, G and SFI it uses
  std::span<const int> streams;
  std::span<const PatchMaps* const> maps;
  float alpha = 1.0f;      // kUpdateReference only
  bool refinement = false; // kSolve only: the stage's refinement's G
};

// A slot's statistics record (face_interface.h, shaders::kStatsFloats floats) as ResidualStats.
ResidualStats stats_record(const float* record);

struct BackendState {
  BackendState(std::shared_ptr<const SfiLayouts> layouts, const VulkanBackendOptions& options);
  // Waits for the device first: after a failed wait, work may still be
  // running on the buffers about to be destroyed.
  ~BackendState();
  BackendState(const BackendState&) = delete;
  BackendState& operator=(const BackendState&) = delete;

  // The per-iteration host step, one function so that it can move to a
  // real GPU's timeline later: the slots' frame records and patch maps into
  // mapped memory, one command buffer with the pass (and its reduction),
  // one submit, one bounded wait. Returns the mapped results: PARAM_VEC4
  // vec4 per slot (kSolve), the statistics record per slot (kStats: read
  // it with stats_record), one vec4 per slot
  // and pixel (kWarp), nothing (kUpdateReference).
  const float* run_pass(const PassRequest& request);
  // Workgroups per slot for a pass over an SFI of `pixels` pixels.
  std::uint32_t blocks_for(std::uint32_t pixels) const;

  // The whole-frame path (face_batch.cpp): the batch entries and slot
  // records into mapped memory, the batch command buffer re-recorded only
  // when its shape changed, one submit; collect_batch() waits and reads.
  void submit_batch(std::span<const FrameRequest> batch, const BatchSettings& settings);
  std::span<const FrameResult> collect_batch();
  // Throws std::logic_error while a batch runs (what `doing` needs is in use).
  void check_idle(const char* doing) const;
  // After a retrain: the stream's candidate belongs to its old model.
  void forget_candidate(int stream);

  VulkanBackendOptions options;
  VulkanContext context;
  FacePipelines pipelines;
  ResidentStreams streams;
  StreamGeometry geometry;
  FrameStore frames;
  CallBuffers call{false};
  CallBuffers batch{true};
  BindingSets sets;
  BindingSets batch_sets;
  ShaderProfile profile;
  ShaderProfile batch_profile;

 private:
  // What the batch command buffer was recorded for.
  struct Recording {
    std::uint32_t slots = 0;
    BatchSettings settings;
    bool profiled = false;
    bool operator==(const Recording&) const = default;
  };
  bool recording_stale(const Recording& wanted) const;
  void record_batch(vkc::CommandBuffer& cmd, const Recording& r);
  // `candidates`: the batch updates references (α < 1).
  PipelineKey batch_key(shaders::Kernel kernel, int stage, bool candidates) const;

  std::optional<Recording> recorded_;
  bool shared_constants_set_ = false;
  bool submitted_ = false;  // a batch waits for collect_batch()
  std::vector<bool> has_candidate_;  // per stream: its last batch left candidate references
  std::vector<FrameResult> results_;
};

}  // namespace face::vulkan
