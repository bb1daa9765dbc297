#pragma once
// One descriptor set per tracker stage, over the stage's G, bias and
// candidate references, its SFI's pixel table and x_ref, the mesh data, and
// the shared frame and call buffers (one BindingSets over the single-pass
// buffers, one over the batch buffers). The statistics and update passes of
// an SFI use the set of the first stage that samples it. A set is rewritten
// (with new texel views) whenever one of its buffers has grown into new
// memory, which only happens between calls.

#include "backend/vulkan/call_buffers.h"
#include "backend/vulkan/face_pipelines.h"
#include "backend/vulkan/frame_store.h"
#include "backend/vulkan/resident_streams.h"
#include "backend/vulkan/stream_geometry.h"
#include "vk/buffer_view.h"
#include "vk/descriptor_pool.h"
#include "vk/descriptor_set.h"

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace face::vulkan {

class BindingSets {
 public:
  BindingSets(const vkc::Device& device, const FacePipelines& pipelines, const ResidentStreams& streams,
              const StreamGeometry& geometry, const FrameStore& frames, const CallBuffers& call, std::string tag);

  // The set of `stage`, rewritten first if any of its buffers moved.
  const vkc::DescriptorSet& get(int stage);
  // Whether get(stage) would rewrite the set (a recording that uses it is stale).
  bool stale(int stage) const;

 private:
  struct StageSet {
    vkc::DescriptorSet set;
    std::vector<vkc::BufferView> views;
    std::vector<std::uint64_t> generations;  // of the buffers it was written with
  };
  std::vector<std::uint64_t> generations(int stage) const;
  // What binding `binding` of `stage`'s set shows.
  const GrowableBuffer& buffer_of(std::uint32_t binding, int stage) const;
  void write(StageSet& s, int stage);

  const vkc::Device& device_;
  const FacePipelines& pipelines_;
  const ResidentStreams& streams_;
  const StreamGeometry& geometry_;
  const FrameStore& frames_;
  const CallBuffers& call_;
  std::string tag_;
  vkc::DescriptorPool pool_;
  std::vector<std::unique_ptr<StageSet>> sets_;
};

}  // namespace face::vulkan
