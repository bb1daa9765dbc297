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

namespace face::vulkan {

// What a pipeline is specialized for (the FACE_SPEC_* constants).
struct PipelineKey {
  shaders::Kernel kernel;
  std::uint32_t pixel_count = 1;
  std::uint32_t patch_count = 1;
  std::uint32_t param_count = 1;
  std::uint32_t out_vec4 = 1;
  bool add_bias = false;
  bool single_block = false;
  auto operator<=>(const PipelineKey&) const = default;
};

class FacePipelines {
 public:
  FacePipelines(const vkc::Device& device, std::uint32_t workgroup_size, FrameLayout frame_layout);

  const vkc::DescriptorSetLayout& set_layout() const { return set_layout_; }
  const vkc::PipelineLayout& layout() const { return layout_; }
  const vkc::ComputePipeline& get(const PipelineKey& key);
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
};

}  // namespace face::vulkan
