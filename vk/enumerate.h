// The two-call "count, then fill" pattern of vkEnumerate*/vkGet*, retried
// while the driver answers VK_INCOMPLETE, with every VkResult checked.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include <vulkan/vulkan.h>

#include "vk/error.h"

namespace vkc {

// `fill(count*, T*)` is the Vulkan call with its leading arguments bound.
template <typename T, typename Fill>
std::vector<T> enumerate(Fill fill, std::string_view call, std::string_view purpose) {
  std::vector<T> items;
  VkResult result = VK_INCOMPLETE;
  while (result == VK_INCOMPLETE) {
    std::uint32_t count = 0;
    check(fill(&count, nullptr), call, purpose);
    items.resize(count);
    result = fill(&count, items.data());
    items.resize(count);
  }
  check(result, call, purpose);
  return items;
}

}  // namespace vkc
