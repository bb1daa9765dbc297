#include "vk/pipeline_layout.h"

#include <string>
#include <utility>

#include "vk/descriptor_set_layout.h"
#include "vk/device.h"
#include "vk/error.h"

namespace vkc {

PipelineLayout::PipelineLayout(const Device& device, const DescriptorSetLayout& set_layout,
                               std::uint32_t push_constant_bytes, std::string_view name)
    : push_constant_bytes_(push_constant_bytes) {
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
  layout_ = decltype(layout_)::create(device.handle(), vkCreatePipelineLayout, info,
                                      "vkCreatePipelineLayout",
                                      "creating pipeline layout '" + std::string(name) + "'");
  device.set_name(VK_OBJECT_TYPE_PIPELINE_LAYOUT, handle(), name);
}

}  // namespace vkc
