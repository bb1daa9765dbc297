// A compute shader module from SPIR-V compiled at build time by
// vkc_add_shader_header() (never at run time).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include <vulkan/vulkan.h>

#include "vk/owner.h"

namespace vkc {

class Device;

class ShaderModule {
 public:
  ShaderModule() = default;
  // `spirv` is the array from the generated header, e.g. ShaderModule(device, axpby_spv, "axpby").
  ShaderModule(const Device& device, std::span<const std::uint32_t> spirv, std::string_view name);

  VkShaderModule handle() const noexcept { return module_.get(); }
  const std::string& name() const noexcept { return name_; }

 private:
  Owner<VkShaderModule, VkDevice, DestroyWith<vkDestroyShaderModule>> module_;
  std::string name_;
};

}  // namespace vkc
