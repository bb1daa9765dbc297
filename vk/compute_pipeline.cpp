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
    : device_(device.handle()), name_(name) {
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
  check(vkCreateComputePipelines(device_, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline_),
        "vkCreateComputePipelines",
        "creating compute pipeline '" + name_ + "' from shader '" + shader.name() + "'");
  device.set_name(VK_OBJECT_TYPE_PIPELINE, pipeline_, name_);
}

ComputePipeline::~ComputePipeline() { destroy(); }

ComputePipeline::ComputePipeline(ComputePipeline&& other) noexcept
    : device_(std::exchange(other.device_, VK_NULL_HANDLE)),
      pipeline_(std::exchange(other.pipeline_, VK_NULL_HANDLE)),
      name_(std::move(other.name_)) {}

ComputePipeline& ComputePipeline::operator=(ComputePipeline&& other) noexcept {
  if (this != &other) {
    destroy();
    device_ = std::exchange(other.device_, VK_NULL_HANDLE);
    pipeline_ = std::exchange(other.pipeline_, VK_NULL_HANDLE);
    name_ = std::move(other.name_);
  }
  return *this;
}

void ComputePipeline::destroy() noexcept {
  if (pipeline_ == VK_NULL_HANDLE) return;
  vkDestroyPipeline(device_, pipeline_, nullptr);
  pipeline_ = VK_NULL_HANDLE;
}

}  // namespace vkc
