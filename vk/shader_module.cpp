#include "vk/shader_module.h"

#include <utility>

#include "vk/device.h"
#include "vk/error.h"

namespace vkc {

ShaderModule::ShaderModule(const Device& device, std::span<const std::uint32_t> spirv,
                           std::string_view name)
    : device_(device.handle()), name_(name) {
  constexpr std::uint32_t kSpirvMagic = 0x07230203;
  if (spirv.size() < 5 || spirv[0] != kSpirvMagic) {
    fail(ErrorKind::kInvalidArgument, "shader '" + name_ + "' is not SPIR-V (bad magic or too short)");
  }
  VkShaderModuleCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO;
  info.codeSize = spirv.size_bytes();
  info.pCode = spirv.data();
  check(vkCreateShaderModule(device_, &info, nullptr, &module_), "vkCreateShaderModule",
        "creating shader module '" + name_ + "'");
  device.set_name(VK_OBJECT_TYPE_SHADER_MODULE, module_, name_);
}

ShaderModule::~ShaderModule() { destroy(); }

ShaderModule::ShaderModule(ShaderModule&& other) noexcept
    : device_(std::exchange(other.device_, VK_NULL_HANDLE)),
      module_(std::exchange(other.module_, VK_NULL_HANDLE)),
      name_(std::move(other.name_)) {}

ShaderModule& ShaderModule::operator=(ShaderModule&& other) noexcept {
  if (this != &other) {
    destroy();
    device_ = std::exchange(other.device_, VK_NULL_HANDLE);
    module_ = std::exchange(other.module_, VK_NULL_HANDLE);
    name_ = std::move(other.name_);
  }
  return *this;
}

void ShaderModule::destroy() noexcept {
  if (module_ == VK_NULL_HANDLE) return;
  vkDestroyShaderModule(device_, module_, nullptr);
  module_ = VK_NULL_HANDLE;
}

}  // namespace vkc
