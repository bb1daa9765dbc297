#include "vk/transfer.h"

#include <cstring>
#include <string>

#include "vk/buffer.h"
#include "vk/command_buffer.h"
#include "vk/device.h"
#include "vk/error.h"

namespace vkc {
namespace {

void check_size(const Buffer& buffer, std::size_t bytes, const char* direction) {
  if (bytes == 0 || bytes > buffer.size()) {
    fail(ErrorKind::kInvalidArgument, std::string(direction) + " of " + std::to_string(bytes) +
                                          " bytes does not fit buffer '" + buffer.name() + "' (" +
                                          std::to_string(buffer.size()) + " bytes)");
  }
}

}  // namespace

void upload(const Device& device, const CommandPool& pool, const Buffer& dst,
            std::span<const std::byte> data, std::chrono::nanoseconds timeout) {
  check_size(dst, data.size(), "upload");
  Buffer staging(device, data.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryKind::kHostVisible,
                 "staging for " + dst.name());
  std::memcpy(staging.bytes().data(), data.data(), data.size());
  CommandBuffer cmd(device, pool, "upload to " + dst.name());
  cmd.begin();
  // The host write above is ordered before the copy by vkQueueSubmit itself.
  cmd.copy_buffer(staging, dst, data.size());
  cmd.buffer_barrier(dst, kTransferWrite, kComputeRead,
                     "the staging copy into " + dst.name() + " before later shaders read it");
  cmd.end();
  Fence fence(device, "upload to " + dst.name());
  device.submit(cmd, fence, "the upload to " + dst.name());
  fence.wait("the upload to " + dst.name(), timeout);
}

void download(const Device& device, const CommandPool& pool, const Buffer& src,
              std::span<std::byte> out, std::chrono::nanoseconds timeout) {
  check_size(src, out.size(), "download");
  Buffer staging(device, out.size(), VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryKind::kHostVisible,
                 "staging for " + src.name());
  CommandBuffer cmd(device, pool, "download from " + src.name());
  cmd.begin();
  cmd.buffer_barrier(src, kComputeWrite, kTransferRead,
                     "earlier shader writes to " + src.name() + " before the copy reads them");
  cmd.copy_buffer(src, staging, out.size());
  cmd.buffer_barrier(staging, kTransferWrite, kHostRead,
                     "the copy into the staging buffer before the host reads it");
  cmd.end();
  Fence fence(device, "download from " + src.name());
  device.submit(cmd, fence, "the download from " + src.name());
  fence.wait("the download from " + src.name(), timeout);
  std::memcpy(out.data(), staging.bytes().data(), out.size());
}

}  // namespace vkc
