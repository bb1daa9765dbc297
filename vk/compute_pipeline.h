// A compute pipeline: one shader module, its layout, and specialization
// constants (e.g. workgroup size via layout(local_size_x_id = 0), or the
// SFI sizes: one shader, several pipelines).
#pragma once

#include <bit>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include <vulkan/vulkan.h>

#include "vk/owner.h"

namespace vkc {

class Device;
class PipelineLayout;
class ShaderModule;

// One 32-bit specialization constant: layout(constant_id = id).
struct SpecConstant {
  std::uint32_t id;
  std::uint32_t bits;  // The value's bit pattern.

  static SpecConstant u32(std::uint32_t id, std::uint32_t value) { return {id, value}; }
  static SpecConstant i32(std::uint32_t id, std::int32_t value) {
    return {id, std::bit_cast<std::uint32_t>(value)};
  }
  static SpecConstant f32(std::uint32_t id, float value) {
    return {id, std::bit_cast<std::uint32_t>(value)};
  }
  static SpecConstant boolean(std::uint32_t id, bool value) { return {id, value ? 1u : 0u}; }
};

class ComputePipeline {
 public:
  ComputePipeline() = default;
  ComputePipeline(const Device& device, const PipelineLayout& layout, const ShaderModule& shader,
                  std::span<const SpecConstant> constants, std::string_view name,
                  const char* entry_point = "main");

  VkPipeline handle() const noexcept { return pipeline_.get(); }
  const std::string& name() const noexcept { return name_; }

 private:
  Owner<VkPipeline, VkDevice, DestroyWith<vkDestroyPipeline>> pipeline_;
  std::string name_;
};

}  // namespace vkc
