#include "vk/descriptor_set_layout.h"

#include <string>
#include <utility>

#include "vk/device.h"
#include "vk/error.h"

namespace vkc {

DescriptorSetLayout::DescriptorSetLayout(const Device& device, std::vector<Binding> bindings,
                                         std::string_view name)
    : bindings_(std::move(bindings)) {
  std::vector<VkDescriptorSetLayoutBinding> vk_bindings;
  for (const Binding& b : bindings_) {
    for (const VkDescriptorSetLayoutBinding& seen : vk_bindings) {
      if (seen.binding == b.binding) {
        fail(ErrorKind::kInvalidArgument, "descriptor set layout '" + std::string(name) +
                                              "' lists binding " + std::to_string(b.binding) +
                                              " twice");
      }
    }
    VkDescriptorSetLayoutBinding vk{};
    vk.binding = b.binding;
    vk.descriptorType = b.type;
    vk.descriptorCount = b.count;
    vk.stageFlags = VK_SHADER_STAGE_COMPUTE_BIT;
    vk_bindings.push_back(vk);
  }
  VkDescriptorSetLayoutCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO;
  info.bindingCount = static_cast<std::uint32_t>(vk_bindings.size());
  info.pBindings = vk_bindings.data();
  layout_ = decltype(layout_)::create(device.handle(), vkCreateDescriptorSetLayout, info,
                                      "vkCreateDescriptorSetLayout",
                                      "creating descriptor set layout '" + std::string(name) + "'");
  device.set_name(VK_OBJECT_TYPE_DESCRIPTOR_SET_LAYOUT, handle(), name);
}

}  // namespace vkc
