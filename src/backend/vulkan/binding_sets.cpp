#include "backend/vulkan/binding_sets.h"

#include "face_interface.h"

#include <string>

namespace face::vulkan {
namespace {

constexpr std::uint32_t kMaxStages = 4;

}  // namespace

BindingSets::BindingSets(const vkc::Device& device, const FacePipelines& pipelines)
    : device_(device),
      pipelines_(pipelines),
      pool_(device, kMaxStages,
            {{VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, 7 * kMaxStages},
             {VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER, kMaxStages},
             {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 3 * kMaxStages}},
            "face descriptor pool") {}

const vkc::DescriptorSet& BindingSets::get(int stage, const ResidentStreams& streams, const FrameStore& frames,
                                           const CallBuffers& call) {
  if (stage < 0 || stage >= static_cast<int>(kMaxStages))
    throw std::out_of_range("stage " + std::to_string(stage) + " out of range");
  while (static_cast<int>(sets_.size()) <= stage) {
    auto s = std::make_unique<StageSet>();
    s->set = vkc::DescriptorSet(device_, pool_, pipelines_.set_layout(), "face set of stage " + std::to_string(sets_.size()));
    sets_.push_back(std::move(s));
  }
  StageSet& s = *sets_[stage];
  const SfiKind sfi = streams.stages().at(stage).sfi;
  const std::vector<std::uint64_t> now = {
      streams.pixels(sfi).generation(), streams.model(stage).generation(), streams.bias(stage).generation(),
      frames.buffer().generation(),     call.slots.generation(),           call.patch_maps.generation(),
      call.partials.generation(),       call.deltas.generation(),          call.warp_out.generation()};
  if (now != s.generations) {
    write(s, stage, streams, frames, call);
    s.generations = now;
  }
  return s.set;
}

void BindingSets::write(StageSet& s, int stage, const ResidentStreams& streams, const FrameStore& frames,
                        const CallBuffers& call) {
  const std::string tag = " (stage " + std::to_string(stage) + ")";
  s.views.clear();
  s.views.reserve(8);
  auto texels = [&](std::uint32_t binding, const GrowableBuffer& buffer, VkFormat format) {
    s.views.emplace_back(device_, buffer.buffer(), format, buffer.name() + " texels" + tag);
    s.set.write_uniform_texel_buffer(binding, s.views.back());
  };
  texels(FACE_BINDING_PIXELS, streams.pixels(streams.stages().at(stage).sfi), VK_FORMAT_R32_UINT);
  texels(FACE_BINDING_MODEL, streams.model(stage), VK_FORMAT_R32G32B32A32_SFLOAT);
  texels(FACE_BINDING_PATCH_MAPS, call.patch_maps, VK_FORMAT_R32G32B32A32_SFLOAT);
  texels(FACE_BINDING_FRAMES, frames.buffer(), frames.texel_format());
  texels(FACE_BINDING_FRAME_WORDS, frames.buffer(), VK_FORMAT_R32_UINT);
  texels(FACE_BINDING_SLOTS, call.slots, VK_FORMAT_R32G32B32A32_UINT);
  texels(FACE_BINDING_BIAS, streams.bias(stage), VK_FORMAT_R32G32B32A32_SFLOAT);
  s.views.emplace_back(device_, streams.model(stage).buffer(), VK_FORMAT_R32_SFLOAT,
                       streams.model(stage).name() + " storage texels" + tag);
  s.set.write_storage_texel_buffer(FACE_BINDING_MODEL_RW, s.views.back());
  s.set.write_storage_buffer(FACE_BINDING_PARTIALS, call.partials.buffer());
  s.set.write_storage_buffer(FACE_BINDING_DELTAS, call.deltas.buffer());
  s.set.write_storage_buffer(FACE_BINDING_WARP_OUT, call.warp_out.buffer());
}

}  // namespace face::vulkan
