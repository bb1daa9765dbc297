#include "vk/shader_module.h"

#include <utility>

#include "vk/device.h"
#include "vk/error.h"

namespace vkc {

ShaderModule::ShaderModule(const Device& device, std::span<const std::uint32_t> spirv,
                           std::string_view name)
    : name_(name) {
  constexpr std::uint32_t kSpirvMagic = 0x07230203;
  if (spirv.size() < 5 || spirv[0] != kSpirvMagic) {
    fail(ErrorKind::kInvalidArgument, "shader '" + name_ + "' is not SPIR-V (bad magic or too short)");
  }
  VkShaderModuleCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO;
  info.codeSize = spirv.size_bytes();
  info.pCode = spirv.data();
  module_ = decltype(module_)::create(device.handle(), vkCreateShaderModule, info,
                                      "vkCreateShaderModule", "creating shader module '" + name_ + "'");
  device.set_name(VK_OBJECT_TYPE_SHADER_MODULE, handle(), name_);
}

}  // namespace vkc
