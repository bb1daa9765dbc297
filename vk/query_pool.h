// Timestamp queries for per-dispatch profiling, converted to nanoseconds
// with timestampPeriod. On a queue with timestampValidBits == 0 the pool is
// "unsupported": writes are skipped and elapsed_ns() returns nullopt.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include <vulkan/vulkan.h>

#include "vk/owner.h"

namespace vkc {

class Device;

class TimestampQueryPool {
 public:
  TimestampQueryPool() = default;
  TimestampQueryPool(const Device& device, std::uint32_t count, std::string_view name);

  VkQueryPool handle() const noexcept { return pool_.get(); }
  std::uint32_t count() const noexcept { return count_; }
  bool supported() const noexcept { return valid_bits_ > 0 && period_ns_ > 0.0f; }
  float period_ns() const noexcept { return period_ns_; }

  // Raw ticks of queries [first, first + n), masked to timestampValidBits.
  // Call after waiting on the fence of the submission that wrote them.
  // Empty when unsupported.
  std::vector<std::uint64_t> read_ticks(std::uint32_t first, std::uint32_t n) const;
  // Time between two written timestamps (handles counter wrap-around).
  std::optional<double> elapsed_ns(std::uint32_t begin, std::uint32_t end) const;

 private:
  Owner<VkQueryPool, VkDevice, DestroyWith<vkDestroyQueryPool>> pool_;
  std::uint32_t count_ = 0;
  std::uint32_t valid_bits_ = 0;
  float period_ns_ = 0.0f;
};

}  // namespace vkc
