#pragma once
// The face shaders on one device: the descriptor set layout they all share
// (bindings from shaders/face_interface.h), one pipeline layout, the shader
// modules, and pipelines specialized per SFI size and parameter count,
// created on first use (compiling one takes tens of milliseconds on lavapipe).

#include "backend/vulkan/vulkan_options.h"
#include "face_shaders.h"
#include "vk/compute_pipeline.h"
#include "vk/descriptor_set_layout.h"
#include "vk/device.h"
#include "vk/pipeline_layout.h"
#include "vk/shader_module.h"

#include <array>
#include <compare>
#include <cstdint>
#include <map>
#include <memory>
#include <vector>

namespace face::vulkan {

// What a pipeline is specialized for (the FACE_SPEC_* constants).
struct PipelineKey {
  shaders::Kernel kernel;
  std::uint32_t pixel_count = 1;
  std::uint32_t patch_count = 1;
  std::uint32_t param_count = 1;
  std::uint32_t models = 1;  // regressions in the stage's model rows (FACE_SPEC_MODELS)
  std::uint32_t out_vec4 = 1;
  bool add_bias = false;
  bool single_block = false;
  // Where the SFI's maps are in FACE_BINDING_PATCH_MAPS: 0 stride means the
  // single passes' table (stride patch_count, offset 0).
  std::uint32_t maps_stride = 0;
  std::uint32_t maps_offset = 0;
  bool to_candidate = false;
  auto operator<=>(const PipelineKey&) const = default;
};

class FacePipelines {
 public:
  FacePipelines(const vkc::Device& device, std::uint32_t workgroup_size, FrameLayout frame_layout);

  const vkc::DescriptorSetLayout& set_layout() const { return set_layout_; }
  const vkc::PipelineLayout& layout() const { return layout_; }
  const vkc::ComputePipeline& get(const PipelineKey& key);
  // The specialization constants every pipeline gets from here on (the mesh
  // and the SFI directory of the whole-frame path, stream_geometry.h).
  void set_shared_constants(std::vector<vkc::SpecConstant> constants) { shared_constants_ = std::move(constants); }
  std::uint32_t workgroup_size() const { return workgroup_size_; }
  FrameLayout frame_layout() const { return frame_layout_; }

 private:
  const vkc::Device& device_;
  std::uint32_t workgroup_size_;
  FrameLayout frame_layout_;
  vkc::DescriptorSetLayout set_layout_;
  vkc::PipelineLayout layout_;
  std::array<vkc::ShaderModule, shaders::kKernelCount> modules_;
  std::map<PipelineKey, std::unique_ptr<vkc::ComputePipeline>> pipelines_;
  std::vector<vkc::SpecConstant> shared_constants_;
};

}  // namespace face::vulkan
