// Blocking staging copies to and from device-local buffers (also work on
// host-visible ones). Each call records, submits and waits on its own
// command buffer, so use them for setup and readback, not per frame.
#pragma once

#include <chrono>
#include <cstddef>
#include <span>

#include "vk/fence.h"

namespace vkc {

class Buffer;
class CommandPool;
class Device;

// Copies `data` into the start of `dst`. Ends with a barrier that makes the
// copy visible to compute shaders submitted later on the same queue.
void upload(const Device& device, const CommandPool& pool, const Buffer& dst,
            std::span<const std::byte> data,
            std::chrono::nanoseconds timeout = kDefaultFenceTimeout);

// Copies the start of `src` into `out`, after compute-shader writes to `src`
// submitted earlier on the same queue.
void download(const Device& device, const CommandPool& pool, const Buffer& src,
              std::span<std::byte> out, std::chrono::nanoseconds timeout = kDefaultFenceTimeout);

}  // namespace vkc
