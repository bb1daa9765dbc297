#pragma once
// The per-call buffers, one set for the single passes and one for the
// whole-frame batches. What the host writes before a submit (slot records,
// the batch entries, and for single passes the patch-map tables, mapped) and
// what the shaders write (partial sums, Δb, states and device patch maps on
// the device; results, statistics and test samples mapped for the host to
// read after the fence). Sized for the largest call so far; a call reuses
// them because the previous one has been waited for.

#include "backend/vulkan/growable_buffer.h"

#include <string>

namespace face::vulkan {

struct CallBuffers {
  // `batch`: the whole-frame set, whose patch maps the device writes.
  explicit CallBuffers(bool batch)
      : slots(vkc::kUniformTexelBuffer, vkc::MemoryKind::kHostVisible, name(batch, "slots")),
        patch_maps(vkc::kUniformTexelBuffer | vkc::kStorageBuffer,
                   batch ? vkc::MemoryKind::kDeviceLocal : vkc::MemoryKind::kHostVisible, name(batch, "patch maps")),
        partials(vkc::kStorageBuffer, vkc::MemoryKind::kDeviceLocal, name(batch, "partial sums")),
        deltas(vkc::kStorageBuffer, batch ? vkc::MemoryKind::kDeviceLocal : vkc::MemoryKind::kHostVisible,
               name(batch, "results")),
        warp_out(vkc::kStorageBuffer, vkc::MemoryKind::kHostVisible, name(batch, "warp samples")),
        states(vkc::kStorageBuffer, vkc::MemoryKind::kDeviceLocal, name(batch, "states")),
        entries(vkc::kStorageBuffer, vkc::MemoryKind::kHostVisible, name(batch, "entries")),
        results(vkc::kStorageBuffer, vkc::MemoryKind::kHostVisible, name(batch, "states and statistics")) {}

  GrowableBuffer slots, patch_maps, partials, deltas, warp_out;
  GrowableBuffer states, entries, results;  // the whole-frame path only

  // Every buffer gets some memory, so that descriptor sets can be written before the first call.
  void allocate(VulkanContext& context) {
    for (GrowableBuffer* b : {&slots, &patch_maps, &partials, &deltas, &warp_out, &states, &entries, &results})
      b->reserve(context, 256, false);
  }

 private:
  static std::string name(bool batch, const char* what) { return std::string(batch ? "batch " : "call ") + what; }
};

}  // namespace face::vulkan
