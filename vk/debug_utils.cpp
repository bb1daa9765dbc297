#include "vk/debug_utils.h"

#include <string>
#include <utility>

#include "vk/error.h"
#include "vk/log.h"

namespace vkc {

DebugUtils::DebugUtils(VkInstance instance, bool extension_enabled, NameObserver on_name) {
  if (!extension_enabled || instance == VK_NULL_HANDLE) return;
  if (on_name) on_name_ = std::make_shared<const NameObserver>(std::move(on_name));
  set_name_ = reinterpret_cast<PFN_vkSetDebugUtilsObjectNameEXT>(
      vkGetInstanceProcAddr(instance, "vkSetDebugUtilsObjectNameEXT"));
  begin_label_ = reinterpret_cast<PFN_vkCmdBeginDebugUtilsLabelEXT>(
      vkGetInstanceProcAddr(instance, "vkCmdBeginDebugUtilsLabelEXT"));
  end_label_ = reinterpret_cast<PFN_vkCmdEndDebugUtilsLabelEXT>(
      vkGetInstanceProcAddr(instance, "vkCmdEndDebugUtilsLabelEXT"));
  insert_label_ = reinterpret_cast<PFN_vkCmdInsertDebugUtilsLabelEXT>(
      vkGetInstanceProcAddr(instance, "vkCmdInsertDebugUtilsLabelEXT"));
  if (!set_name_ || !begin_label_ || !end_label_ || !insert_label_) *this = DebugUtils();
}

void DebugUtils::set_object_name(VkDevice device, VkObjectType type, std::uint64_t handle,
                                 std::string_view name) const noexcept {
  if (!set_name_ || handle == 0 || name.empty()) return;
  try {
    const std::string name_z(name);
    VkDebugUtilsObjectNameInfoEXT info{};
    info.sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_OBJECT_NAME_INFO_EXT;
    info.objectType = type;
    info.objectHandle = handle;
    info.pObjectName = name_z.c_str();
    const VkResult result = set_name_(device, &info);
    if (result != VK_SUCCESS) {
      log_line({}, "warning: " + describe_failure(result, "vkSetDebugUtilsObjectNameEXT",
                                                  "naming object '" + name_z + "'"));
    } else if (on_name_) {
      (*on_name_)(type, name);
    }
  } catch (...) {
    // Out of host memory while building the name: naming is only a debugging aid.
  }
}

namespace {

// Calls `record(cmd, &label_info)` with `label` as a NUL-terminated name.
template <typename Record>
void record_label(Record record, VkCommandBuffer cmd, std::string_view label) {
  const std::string label_z(label);
  VkDebugUtilsLabelEXT info{};
  info.sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_LABEL_EXT;
  info.pLabelName = label_z.c_str();
  record(cmd, &info);
}

}  // namespace

void DebugUtils::begin_label(VkCommandBuffer cmd, std::string_view label) const {
  if (begin_label_) record_label(begin_label_, cmd, label);
}

void DebugUtils::end_label(VkCommandBuffer cmd) const {
  if (end_label_) end_label_(cmd);
}

void DebugUtils::insert_label(VkCommandBuffer cmd, std::string_view label) const {
  if (insert_label_) record_label(insert_label_, cmd, label);
}

}  // namespace vkc
