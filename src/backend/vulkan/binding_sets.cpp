#include "backend/vulkan/binding_sets.h"

#include "face_bindings.h"
#include "face_interface.h"

#include <stdexcept>
#include <string>

namespace face::vulkan {
namespace {

constexpr std::uint32_t kMaxStages = 4;

// Room for one set per stage of every binding in the table.
std::vector<VkDescriptorPoolSize> pool_sizes() {
  std::vector<VkDescriptorPoolSize> sizes;
  for (VkDescriptorType type : {shaders::kUniformTexel, shaders::kStorageTexel, shaders::kStorageBuffer}) {
    if (const std::uint32_t n = shaders::binding_count(type)) sizes.push_back({type, n * kMaxStages});
  }
  return sizes;
}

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
      pool_(device, kMaxStages, pool_sizes(), "face descriptor pool (" + tag_ + ")") {}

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

const GrowableBuffer& BindingSets::buffer_of(std::uint32_t binding, int stage) const {
  switch (binding) {
    case FACE_BINDING_MODEL:
    case FACE_BINDING_MODEL_RW: return streams_.model(stage);
    case FACE_BINDING_PATCH_MAPS:
    case FACE_BINDING_MAPS_OUT: return call_.patch_maps;
    case FACE_BINDING_FRAMES:
    case FACE_BINDING_FRAME_WORDS: return frames_.buffer();
    case FACE_BINDING_SLOTS: return call_.slots;
    case FACE_BINDING_PIXELS: return streams_.pixels(streams_.stages().at(stage).sfi);
    case FACE_BINDING_BIAS: return streams_.bias(stage);
    case FACE_BINDING_PARTIALS: return call_.partials;
    case FACE_BINDING_DELTAS: return call_.deltas;
    case FACE_BINDING_WARP_OUT: return call_.warp_out;
    case FACE_BINDING_PERSON: return geometry_.person();
    case FACE_BINDING_MESH: return geometry_.mesh();
    case FACE_BINDING_PATCH_TABLE: return geometry_.patch_table();
    case FACE_BINDING_STATES: return call_.states;
    case FACE_BINDING_BATCH: return call_.entries;
    case FACE_BINDING_RESULTS: return call_.results;
    case FACE_BINDING_CANDIDATE: return streams_.candidate(stage);
  }
  throw std::logic_error("binding " + std::to_string(binding) + " of the table has no buffer in BindingSets");
}

// Every binding of the table: a view in the table's format (the frames' in
// the chosen layout's) for texel buffers, the whole buffer otherwise.
void BindingSets::write(StageSet& s, int stage) {
  const std::string tag = " (stage " + std::to_string(stage) + ", " + tag_ + ")";
  s.views.clear();
  s.views.reserve(shaders::binding_count(shaders::kUniformTexel) + shaders::binding_count(shaders::kStorageTexel));
  for (const shaders::BindingSpec& b : shaders::kFaceBindings) {
    const GrowableBuffer& buffer = buffer_of(b.binding, stage);
    if (b.type == shaders::kStorageBuffer) {
      s.set.write_storage_buffer(b.binding, buffer.buffer());
      continue;
    }
    const VkFormat format = b.format == shaders::kFramesFormat ? frames_.texel_format() : b.format;
    s.views.emplace_back(device_, buffer.buffer(), format, buffer.name() + " " + std::string(b.name) + tag);
    if (b.type == shaders::kStorageTexel) {
      s.set.write_storage_texel_buffer(b.binding, s.views.back());
    } else {
      s.set.write_uniform_texel_buffer(b.binding, s.views.back());
    }
  }
}

}  // namespace face::vulkan
