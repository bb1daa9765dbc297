#include "vk/pipeline_layout.h"

#include <string>
#include <utility>

#include "vk/descriptor_set_layout.h"
#include "vk/device.h"
#include "vk/error.h"

namespace vkc {

PipelineLayout::PipelineLayout(const Device& device, const DescriptorSetLayout& set_layout,
                               std::uint32_t push_constant_bytes, std::string_view name)
    : device_(device.handle()), push_constant_bytes_(push_constant_bytes) {
  const std::uint32_t limit = device.limits().maxPushConstantsSize;
  if (push_constant_bytes % 4 != 0 || push_constant_bytes > limit) {
    fail(ErrorKind::kInvalidArgument, "pipeline layout '" + std::string(name) + "': " +
                                          std::to_string(push_constant_bytes) +
                                          " push-constant bytes must be a multiple of 4 and at "
                                          "most maxPushConstantsSize " + std::to_string(limit));
  }
  const VkDescriptorSetLayout set = set_layout.handle();
  VkPushConstantRange range{VK_SHADER_STAGE_COMPUTE_BIT, 0, push_constant_bytes};
  VkPipelineLayoutCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO;
  info.setLayoutCount = 1;
  info.pSetLayouts = &set;
  info.pushConstantRangeCount = push_constant_bytes > 0 ? 1 : 0;
  info.pPushConstantRanges = &range;
  check(vkCreatePipelineLayout(device_, &info, nullptr, &layout_), "vkCreatePipelineLayout",
        "creating pipeline layout '" + std::string(name) + "'");
  device.set_name(VK_OBJECT_TYPE_PIPELINE_LAYOUT, layout_, name);
}

PipelineLayout::~PipelineLayout() { destroy(); }

PipelineLayout::PipelineLayout(PipelineLayout&& other) noexcept
    : device_(std::exchange(other.device_, VK_NULL_HANDLE)),
      layout_(std::exchange(other.layout_, VK_NULL_HANDLE)),
      push_constant_bytes_(std::exchange(other.push_constant_bytes_, 0)) {}

PipelineLayout& PipelineLayout::operator=(PipelineLayout&& other) noexcept {
  if (this != &other) {
    destroy();
    device_ = std::exchange(other.device_, VK_NULL_HANDLE);
    layout_ = std::exchange(other.layout_, VK_NULL_HANDLE);
    push_constant_bytes_ = std::exchange(other.push_constant_bytes_, 0);
  }
  return *this;
}

void PipelineLayout::destroy() noexcept {
  if (layout_ == VK_NULL_HANDLE) return;
  vkDestroyPipelineLayout(device_, layout_, nullptr);
  layout_ = VK_NULL_HANDLE;
}

}  // namespace vkc
