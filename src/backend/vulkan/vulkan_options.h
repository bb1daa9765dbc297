#pragma once
// How the Vulkan backend picks its device and tunes its dispatches. Every
// tuning field defaults to "chosen for the device" (0 or kAuto) so that
// tools and tests only set what they mean to change.

#include "vk/instance.h"
#include "vk/log.h"

#include <chrono>
#include <cstdint>
#include <functional>
#include <string>

namespace face {

// How frames are stored on the device for the bilinear sample (see
// FACE_FRAMES_* in shaders/face_interface.h).
enum class FrameLayout {
  kAuto,   // chosen for the device: bytes (see choose_frame_layout in vulkan_backend.cpp)
  kBytes,  // as they are: 4 fetches per sample
  kPairs,  // stored twice, one byte apart: 2 fetches per sample
  kQuads,  // each pixel's 2×2 neighbourhood in a word built by the host, 4 bytes per pixel: 1 fetch
};
const char* frame_layout_name(FrameLayout layout);  // "auto", "bytes", "pairs", "quads"

struct VulkanBackendOptions {
  // Device index or case-insensitive name substring; empty: $CCA_VK_DEVICE,
  // then discrete > integrated > virtual > CPU (vk/physical_device.h).
  std::string device;
  // The Khronos validation layer (required when on: tests fail without it).
  bool validation = false;
  // Also the layer's synchronization validation (catches missing barriers; slower).
  bool synchronization_validation = false;
  // Receives every validation warning and error (tests fail on any); when
  // empty they are only counted (validation_message_count()).
  std::function<void(const vkc::ValidationMessage&)> on_validation_message;
  // Where the device choice and tuning are reported; stderr when empty.
  vkc::LogSink log;
  // Sees the debug-utils name of every object the backend creates (tests
  // check that all are named); never called without VK_EXT_debug_utils.
  vkc::NameObserver on_object_name;
  // Timestamps around each dispatch, per shader and stage and frame
  // (profile()); they slow lavapipe down, see shader_profile.h.
  bool profile = false;
  // A wait for the device longer than this is an error (device lost or hung), never a hang.
  std::chrono::nanoseconds fence_timeout = std::chrono::seconds(20);
  // Invocations per workgroup, a power of two in [8, 1024]; 0: 8 on CPU
  // devices (one SIMD fiber: llvmpipe runs a workgroup's fibers one after
  // another, so a single fiber walks memory in order), 128 on GPUs.
  std::uint32_t workgroup_size = 0;
  // Workgroups per stream and pass (each a contiguous pixel range; more than
  // one adds the reduce pass); 0: one on CPU devices, about 8 pixels per
  // invocation on GPUs.
  std::uint32_t blocks_per_stream = 0;
  // How frames are stored for the bilinear sample.
  FrameLayout frame_layout = FrameLayout::kAuto;

  // Throws std::invalid_argument naming the offending field.
  void Check() const;
};

}  // namespace face
