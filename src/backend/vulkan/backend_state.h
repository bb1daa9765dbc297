#pragma once
// Everything a VulkanBackend owns, in construction order (destroyed in
// reverse, the device last), and the per-iteration host step run_pass().

#include "backend/vulkan/binding_sets.h"
#include "backend/vulkan/call_buffers.h"
#include "backend/vulkan/face_pipelines.h"
#include "backend/vulkan/frame_store.h"
#include "backend/vulkan/resident_streams.h"
#include "backend/vulkan/shader_profile.h"
#include "backend/vulkan/vulkan_context.h"
#include "sfi/patch_maps.h"

#include <span>

namespace face::vulkan {

// One call of a pass over several streams.
struct PassRequest {
  shaders::Kernel kernel;  // kSolve, kStats, kUpdateReference or kWarp
  int stage = 0;           // whose descriptor set, G and SFI it uses
  std::span<const int> streams;
  std::span<const PatchMaps* const> maps;
  float alpha = 1.0f;      // kUpdateReference only
};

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
  // vec4 per slot (kSolve), one vec4 per slot (kStats), one vec4 per slot
  // and pixel (kWarp), nothing (kUpdateReference).
  const float* run_pass(const PassRequest& request);
  // Workgroups per slot for a pass over an SFI of `pixels` pixels.
  std::uint32_t blocks_for(std::uint32_t pixels) const;

  VulkanBackendOptions options;
  VulkanContext context;
  FacePipelines pipelines;
  ResidentStreams streams;
  FrameStore frames;
  CallBuffers call;
  BindingSets sets;
  ShaderProfile profile;
};

}  // namespace face::vulkan
