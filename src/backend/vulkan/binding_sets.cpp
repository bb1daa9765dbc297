#include "backend/vulkan/binding_sets.h"

#include "face_interface.h"

#include <string>

namespace face::vulkan {
namespace {

constexpr std::uint32_t kMaxStages = 4;

}  // namespace

BindingSets::BindingSets(const vkc::Device& device, const FacePipelines& pipelines, const ResidentStreams& streams,
                         const StreamGeometry& geometry, const FrameStore& frames, const CallBuffers& call,
                         std::string tag)
    : device_(device),
      pipelines_(pipelines),
      streams_(streams),
      geometry_(geometry),
      frames_(frames),
      call_(call),
      tag_(std::move(tag)),
      pool_(device, kMaxStages,
            {{VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, 10 * kMaxStages},
             {VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER, kMaxStages},
             {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 8 * kMaxStages}},
            "face descriptor pool (" + tag_ + ")") {}

std::vector<std::uint64_t> BindingSets::generations(int stage) const {
  const SfiKind sfi = streams_.stages().at(stage).sfi;
  return {streams_.pixels(sfi).generation(), streams_.model(stage).generation(),
          streams_.bias(stage).generation(),  streams_.candidate(stage).generation(),
          geometry_.person().generation(),    geometry_.mesh().generation(),
          geometry_.patch_table().generation(), frames_.buffer().generation(),
          call_.slots.generation(),           call_.patch_maps.generation(),
          call_.partials.generation(),        call_.deltas.generation(),
          call_.warp_out.generation(),        call_.states.generation(),
          call_.entries.generation(),         call_.results.generation()};
}

bool BindingSets::stale(int stage) const {
  return stage >= static_cast<int>(sets_.size()) || generations(stage) != sets_[stage]->generations;
}

const vkc::DescriptorSet& BindingSets::get(int stage) {
  if (stage < 0 || stage >= static_cast<int>(kMaxStages))
    throw std::out_of_range("stage " + std::to_string(stage) + " out of range");
  while (static_cast<int>(sets_.size()) <= stage) {
    auto s = std::make_unique<StageSet>();
    s->set = vkc::DescriptorSet(device_, pool_, pipelines_.set_layout(),
                                "face set of stage " + std::to_string(sets_.size()) + " (" + tag_ + ")");
    sets_.push_back(std::move(s));
  }
  StageSet& s = *sets_[stage];
  std::vector<std::uint64_t> now = generations(stage);
  if (now != s.generations) {
    write(s, stage);
    s.generations = std::move(now);
  }
  return s.set;
}

void BindingSets::write(StageSet& s, int stage) {
  const std::string tag = " (stage " + std::to_string(stage) + ", " + tag_ + ")";
  s.views.clear();
  s.views.reserve(11);
  auto texels = [&](std::uint32_t binding, const GrowableBuffer& buffer, VkFormat format) {
    s.views.emplace_back(device_, buffer.buffer(), format, buffer.name() + " texels" + tag);
    s.set.write_uniform_texel_buffer(binding, s.views.back());
  };
  texels(FACE_BINDING_PIXELS, streams_.pixels(streams_.stages().at(stage).sfi), VK_FORMAT_R32_UINT);
  texels(FACE_BINDING_MODEL, streams_.model(stage), VK_FORMAT_R32G32B32A32_SFLOAT);
  texels(FACE_BINDING_PATCH_MAPS, call_.patch_maps, VK_FORMAT_R32G32B32A32_SFLOAT);
  texels(FACE_BINDING_FRAMES, frames_.buffer(), frames_.texel_format());
  texels(FACE_BINDING_FRAME_WORDS, frames_.buffer(), VK_FORMAT_R32_UINT);
  texels(FACE_BINDING_SLOTS, call_.slots, VK_FORMAT_R32G32B32A32_UINT);
  texels(FACE_BINDING_BIAS, streams_.bias(stage), VK_FORMAT_R32G32B32A32_SFLOAT);
  texels(FACE_BINDING_PERSON, geometry_.person(), VK_FORMAT_R32G32B32A32_SFLOAT);
  texels(FACE_BINDING_MESH, geometry_.mesh(), VK_FORMAT_R32G32B32A32_SFLOAT);
  texels(FACE_BINDING_PATCH_TABLE, geometry_.patch_table(), VK_FORMAT_R32G32B32A32_SFLOAT);
  s.views.emplace_back(device_, streams_.model(stage).buffer(), VK_FORMAT_R32_SFLOAT,
                       streams_.model(stage).name() + " storage texels" + tag);
  s.set.write_storage_texel_buffer(FACE_BINDING_MODEL_RW, s.views.back());
  s.set.write_storage_buffer(FACE_BINDING_PARTIALS, call_.partials.buffer());
  s.set.write_storage_buffer(FACE_BINDING_DELTAS, call_.deltas.buffer());
  s.set.write_storage_buffer(FACE_BINDING_WARP_OUT, call_.warp_out.buffer());
  s.set.write_storage_buffer(FACE_BINDING_MAPS_OUT, call_.patch_maps.buffer());
  s.set.write_storage_buffer(FACE_BINDING_STATES, call_.states.buffer());
  s.set.write_storage_buffer(FACE_BINDING_BATCH, call_.entries.buffer());
  s.set.write_storage_buffer(FACE_BINDING_RESULTS, call_.results.buffer());
  s.set.write_storage_buffer(FACE_BINDING_CANDIDATE, streams_.candidate(stage).buffer());
}

}  // namespace face::vulkan
