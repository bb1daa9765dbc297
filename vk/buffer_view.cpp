#include "vk/buffer_view.h"

#include <string>
#include <utility>

#include "vk/buffer.h"
#include "vk/device.h"
#include "vk/error.h"

namespace vkc {

namespace {

struct FormatInfo {
  VkFormat format;
  const char* name;
  std::uint32_t size;
};

constexpr FormatInfo kFormats[] = {
    {VK_FORMAT_R8_UNORM, "R8_UNORM", 1},
    {VK_FORMAT_R8_UINT, "R8_UINT", 1},
    {VK_FORMAT_R8G8_UNORM, "R8G8_UNORM", 2},
    {VK_FORMAT_R16_SFLOAT, "R16_SFLOAT", 2},
    {VK_FORMAT_R8G8B8A8_UNORM, "R8G8B8A8_UNORM", 4},
    {VK_FORMAT_R16G16_SFLOAT, "R16G16_SFLOAT", 4},
    {VK_FORMAT_R32_SFLOAT, "R32_SFLOAT", 4},
    {VK_FORMAT_R32_UINT, "R32_UINT", 4},
    {VK_FORMAT_R32_SINT, "R32_SINT", 4},
    {VK_FORMAT_R32G32_SFLOAT, "R32G32_SFLOAT", 8},
    {VK_FORMAT_R16G16B16A16_SFLOAT, "R16G16B16A16_SFLOAT", 8},
    {VK_FORMAT_R32G32B32A32_SFLOAT, "R32G32B32A32_SFLOAT", 16},
    {VK_FORMAT_R32G32B32A32_UINT, "R32G32B32A32_UINT", 16},
};

const FormatInfo* find_format(VkFormat format) {
  for (const FormatInfo& f : kFormats) {
    if (f.format == format) return &f;
  }
  return nullptr;
}

}  // namespace

std::uint32_t texel_size(VkFormat format) {
  const FormatInfo* f = find_format(format);
  return f ? f->size : 0;
}

std::string format_name(VkFormat format) {
  const FormatInfo* f = find_format(format);
  return f ? std::string("VK_FORMAT_") + f->name : "VkFormat(" + std::to_string(format) + ")";
}

BufferView::BufferView(const Device& device, const Buffer& buffer, VkFormat format,
                       std::string_view name, VkDeviceSize offset, VkDeviceSize range)
    : format_(format) {
  const std::string what = "texel view '" + std::string(name) + "' on buffer '" + buffer.name() + "'";
  const std::uint32_t size = texel_size(format);
  if (size == 0) {
    fail(ErrorKind::kInvalidArgument, what + ": format " + format_name(format) +
                                          " is not in vkc::texel_size()");
  }
  const bool uniform = buffer.usage() & VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT;
  const bool storage = buffer.usage() & VK_BUFFER_USAGE_STORAGE_TEXEL_BUFFER_BIT;
  if (!uniform && !storage) {
    fail(ErrorKind::kInvalidArgument, what + ": the buffer has neither texel-buffer usage");
  }
  VkFormatProperties properties;
  vkGetPhysicalDeviceFormatProperties(device.physical().handle, format, &properties);
  const VkFormatFeatureFlags needed =
      (uniform ? VK_FORMAT_FEATURE_UNIFORM_TEXEL_BUFFER_BIT : 0) |
      (storage ? VK_FORMAT_FEATURE_STORAGE_TEXEL_BUFFER_BIT : 0);
  if ((properties.bufferFeatures & needed) != needed) {
    fail(ErrorKind::kUnsupported, what + ": format " + format_name(format) +
                                      " does not support this texel-buffer usage on " +
                                      device.physical().info.name);
  }
  const VkDeviceSize alignment = device.limits().minTexelBufferOffsetAlignment;
  if (offset % alignment != 0 || offset >= buffer.size()) {
    fail(ErrorKind::kInvalidArgument,
         what + ": offset " + std::to_string(offset) + " must be below the buffer size " +
             std::to_string(buffer.size()) + " and a multiple of minTexelBufferOffsetAlignment " +
             std::to_string(alignment));
  }
  const VkDeviceSize bytes = range == VK_WHOLE_SIZE ? (buffer.size() - offset) / size * size : range;
  if (bytes == 0 || bytes % size != 0 || offset + bytes > buffer.size()) {
    fail(ErrorKind::kInvalidArgument, what + ": range " + std::to_string(bytes) +
                                          " is not a positive multiple of " + std::to_string(size) +
                                          " within the buffer");
  }
  texel_count_ = bytes / size;
  if (texel_count_ > device.limits().maxTexelBufferElements) {
    fail(ErrorKind::kUnsupported, what + ": " + std::to_string(texel_count_) +
                                      " texels exceed maxTexelBufferElements " +
                                      std::to_string(device.limits().maxTexelBufferElements));
  }
  VkBufferViewCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_BUFFER_VIEW_CREATE_INFO;
  info.buffer = buffer.handle();
  info.format = format;
  info.offset = offset;
  info.range = bytes;
  view_ = decltype(view_)::create(device.handle(), vkCreateBufferView, info, "vkCreateBufferView",
                                  "creating " + what);
  device.set_name(VK_OBJECT_TYPE_BUFFER_VIEW, handle(), name);
}

}  // namespace vkc
