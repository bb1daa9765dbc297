#pragma once
// One descriptor set per tracker stage, over the stage's G and bias, its
// SFI's pixel table and x_ref, and the shared frame and call buffers. The
// statistics and update passes of an SFI use the set of the first stage
// that samples it. A set is rewritten (with new texel views) whenever one of
// its buffers has grown into new memory, which only happens between calls.

#include "backend/vulkan/call_buffers.h"
#include "backend/vulkan/face_pipelines.h"
#include "backend/vulkan/frame_store.h"
#include "backend/vulkan/resident_streams.h"
#include "vk/buffer_view.h"
#include "vk/descriptor_pool.h"
#include "vk/descriptor_set.h"

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

namespace face::vulkan {

class BindingSets {
 public:
  BindingSets(const vkc::Device& device, const FacePipelines& pipelines);

  // The set of `stage`, rewritten first if any of its buffers moved.
  const vkc::DescriptorSet& get(int stage, const ResidentStreams& streams, const FrameStore& frames,
                                const CallBuffers& call);

 private:
  struct StageSet {
    vkc::DescriptorSet set;
    std::vector<vkc::BufferView> views;
    std::vector<std::uint64_t> generations;  // of the buffers it was written with
  };
  void write(StageSet& s, int stage, const ResidentStreams& streams, const FrameStore& frames,
             const CallBuffers& call);

  const vkc::Device& device_;
  const FacePipelines& pipelines_;
  vkc::DescriptorPool pool_;
  std::vector<std::unique_ptr<StageSet>> sets_;
};

}  // namespace face::vulkan
