#include "backend/vulkan/face_pipelines.h"

#include "face_bindings.h"
#include "face_interface.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace face::vulkan {
namespace {

// The set layout, straight from the binding table.
std::vector<vkc::Binding> face_bindings() {
  std::vector<vkc::Binding> out;
  for (const shaders::BindingSpec& b : shaders::kFaceBindings) out.push_back({b.binding, b.type});
  return out;
}

std::array<vkc::ShaderModule, shaders::kKernelCount> make_modules(const vkc::Device& device) {
  using shaders::Kernel;
  auto module = [&](Kernel k) { return vkc::ShaderModule(device, shaders::spirv(k), shaders::kernel_name(k)); };
  return {module(Kernel::kSolve),  module(Kernel::kStats),  module(Kernel::kReduce), module(Kernel::kUpdateReference),
          module(Kernel::kWarp),   module(Kernel::kStep),   module(Kernel::kCommit), module(Kernel::kFinish)};
}

}  // namespace

FacePipelines::FacePipelines(const vkc::Device& device, std::uint32_t workgroup_size, FrameLayout frame_layout)
    : device_(device),
      workgroup_size_(workgroup_size),
      frame_layout_(frame_layout),
      set_layout_(device, face_bindings(), "face set layout"),
      layout_(device, set_layout_, sizeof(shaders::FacePush), "face pipeline layout"),
      modules_(make_modules(device)) {
  if (frame_layout == FrameLayout::kAuto) throw std::invalid_argument("the pipelines need a chosen frame layout");
}

const vkc::ComputePipeline& FacePipelines::get(const PipelineKey& key) {
  auto found = pipelines_.find(key);
  if (found != pipelines_.end()) return *found->second;
  std::vector<vkc::SpecConstant> constants = {
      vkc::SpecConstant::u32(FACE_SPEC_WORKGROUP_SIZE, workgroup_size_),
      vkc::SpecConstant::u32(FACE_SPEC_PIXEL_COUNT, key.pixel_count),
      vkc::SpecConstant::u32(FACE_SPEC_PATCH_COUNT, key.patch_count),
      vkc::SpecConstant::u32(FACE_SPEC_PARAM_COUNT, key.param_count),
      vkc::SpecConstant::u32(FACE_SPEC_MODELS, key.models),
      vkc::SpecConstant::u32(FACE_SPEC_OUT_VEC4, key.out_vec4),
      vkc::SpecConstant::u32(FACE_SPEC_FRAME_LAYOUT,
                             frame_layout_ == FrameLayout::kQuads   ? FACE_FRAMES_QUADS
                             : frame_layout_ == FrameLayout::kPairs ? FACE_FRAMES_PAIRS
                                                                    : FACE_FRAMES_BYTES),
      vkc::SpecConstant::boolean(FACE_SPEC_ADD_BIAS, key.add_bias),
      vkc::SpecConstant::boolean(FACE_SPEC_SINGLE_BLOCK, key.single_block),
      vkc::SpecConstant::u32(FACE_SPEC_MAPS_STRIDE, key.maps_stride ? key.maps_stride : key.patch_count),
      vkc::SpecConstant::u32(FACE_SPEC_MAPS_OFFSET, key.maps_offset),
      vkc::SpecConstant::boolean(FACE_SPEC_TO_CANDIDATE, key.to_candidate)};
  constants.insert(constants.end(), shared_constants_.begin(), shared_constants_.end());
  const std::string name = std::string(shaders::kernel_name(key.kernel)) +
                           " pipeline n=" + std::to_string(key.pixel_count) +
                           " p=" + std::to_string(key.param_count) + (key.single_block ? " single" : "") +
                           (key.maps_stride ? " batch" : "") + (key.to_candidate ? " candidate" : "");
  auto pipeline = std::make_unique<vkc::ComputePipeline>(device_, layout_, modules_[static_cast<int>(key.kernel)],
                                                         constants, name);
  return *pipelines_.emplace(key, std::move(pipeline)).first->second;
}

}  // namespace face::vulkan
