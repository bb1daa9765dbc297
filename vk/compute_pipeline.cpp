#include "vk/compute_pipeline.h"

#include <utility>
#include <vector>

#include "vk/device.h"
#include "vk/error.h"
#include "vk/pipeline_layout.h"
#include "vk/shader_module.h"

namespace vkc {

ComputePipeline::ComputePipeline(const Device& device, const PipelineLayout& layout,
                                 const ShaderModule& shader, std::span<const SpecConstant> constants,
                                 std::string_view name, const char* entry_point)
    : name_(name) {
  std::vector<VkSpecializationMapEntry> entries;
  std::vector<std::uint32_t> data;
  for (const SpecConstant& c : constants) {
    for (const VkSpecializationMapEntry& seen : entries) {
      if (seen.constantID == c.id) {
        fail(ErrorKind::kInvalidArgument, "pipeline '" + name_ + "' sets specialization constant " +
                                              std::to_string(c.id) + " twice");
      }
    }
    entries.push_back({c.id, static_cast<std::uint32_t>(data.size() * sizeof(std::uint32_t)),
                       sizeof(std::uint32_t)});
    data.push_back(c.bits);
  }
  VkSpecializationInfo specialization{};
  specialization.mapEntryCount = static_cast<std::uint32_t>(entries.size());
  specialization.pMapEntries = entries.data();
  specialization.dataSize = data.size() * sizeof(std::uint32_t);
  specialization.pData = data.data();

  VkComputePipelineCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO;
  info.stage.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
  info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  info.stage.module = shader.handle();
  info.stage.pName = entry_point;
  info.stage.pSpecializationInfo = entries.empty() ? nullptr : &specialization;
  info.layout = layout.handle();
  pipeline_ = decltype(pipeline_)::create_by(
      device.handle(),
      [&](VkPipeline* out) {
        return vkCreateComputePipelines(device.handle(), VK_NULL_HANDLE, 1, &info, nullptr, out);
      },
      "vkCreateComputePipelines",
      "creating compute pipeline '" + name_ + "' from shader '" + shader.name() + "'");
  device.set_name(VK_OBJECT_TYPE_PIPELINE, handle(), name_);
}

}  // namespace vkc
