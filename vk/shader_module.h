// A compute shader module from SPIR-V compiled at build time by
// vkc_add_shader_header() (never at run time).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include <vulkan/vulkan.h>

namespace vkc {

class Device;

class ShaderModule {
 public:
  ShaderModule() = default;
  // `spirv` is the array from the generated header, e.g. ShaderModule(device, axpby_spv, "axpby").
  ShaderModule(const Device& device, std::span<const std::uint32_t> spirv, std::string_view name);
  ~ShaderModule();
  ShaderModule(const ShaderModule&) = delete;
  ShaderModule& operator=(const ShaderModule&) = delete;
  ShaderModule(ShaderModule&& other) noexcept;
  ShaderModule& operator=(ShaderModule&& other) noexcept;

  VkShaderModule handle() const noexcept { return module_; }
  const std::string& name() const noexcept { return name_; }

 private:
  void destroy() noexcept;

  VkDevice device_ = VK_NULL_HANDLE;
  VkShaderModule module_ = VK_NULL_HANDLE;
  std::string name_;
};

}  // namespace vkc
