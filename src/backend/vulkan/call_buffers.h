#pragma once
// The per-call buffers: what the host writes before a submit (slot records
// and patch-map tables, mapped) and what the shaders write (partial sums on
// the device; Δb, statistics and test samples mapped for the host to read
// after the fence). Sized for the largest call so far; a call reuses them
// because the previous one has been waited for.

#include "backend/vulkan/growable_buffer.h"

namespace face::vulkan {

struct CallBuffers {
  GrowableBuffer slots{vkc::kUniformTexelBuffer, vkc::MemoryKind::kHostVisible, "call slots"};
  GrowableBuffer patch_maps{vkc::kUniformTexelBuffer, vkc::MemoryKind::kHostVisible, "call patch maps"};
  GrowableBuffer partials{vkc::kStorageBuffer, vkc::MemoryKind::kDeviceLocal, "call partial sums"};
  GrowableBuffer deltas{vkc::kStorageBuffer, vkc::MemoryKind::kHostVisible, "call results"};
  GrowableBuffer warp_out{vkc::kStorageBuffer, vkc::MemoryKind::kHostVisible, "call warp samples"};

  // Every buffer gets some memory, so that descriptor sets can be written before the first call.
  void allocate(VulkanContext& context) {
    for (GrowableBuffer* b : {&slots, &patch_maps, &partials, &deltas, &warp_out}) b->reserve(context, 256, false);
  }
};

}  // namespace face::vulkan
