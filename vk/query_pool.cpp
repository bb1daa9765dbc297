#include "vk/query_pool.h"

#include <string>
#include <utility>

#include "vk/device.h"
#include "vk/error.h"

namespace vkc {
namespace {

std::uint64_t valid_mask(std::uint32_t bits) {
  return bits >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << bits) - 1;
}

}  // namespace

TimestampQueryPool::TimestampQueryPool(const Device& device, std::uint32_t count,
                                       std::string_view name)
    : count_(count),
      valid_bits_(device.timestamp_valid_bits()),
      period_ns_(device.limits().timestampPeriod) {
  VkQueryPoolCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO;
  info.queryType = VK_QUERY_TYPE_TIMESTAMP;
  info.queryCount = count;
  pool_ = decltype(pool_)::create(device.handle(), vkCreateQueryPool, info, "vkCreateQueryPool",
                                  "creating timestamp query pool '" + std::string(name) + "'");
  device.set_name(VK_OBJECT_TYPE_QUERY_POOL, handle(), name);
}

std::vector<std::uint64_t> TimestampQueryPool::read_ticks(std::uint32_t first,
                                                          std::uint32_t n) const {
  if (!supported() || n == 0) return {};
  if (first + n > count_) {
    fail(ErrorKind::kInvalidArgument, "timestamp queries [" + std::to_string(first) + ", " +
                                          std::to_string(first + n) + ") exceed the pool's " +
                                          std::to_string(count_));
  }
  std::vector<std::uint64_t> ticks(n);
  // No WAIT_BIT: waiting on a query that was never written can hang, so the
  // caller waits on the submission's fence first and we report VK_NOT_READY.
  const VkResult result = vkGetQueryPoolResults(pool_.parent(), handle(), first, n,
                                                n * sizeof(std::uint64_t), ticks.data(),
                                                sizeof(std::uint64_t), VK_QUERY_RESULT_64_BIT);
  if (result == VK_NOT_READY) {
    fail(ErrorKind::kInvalidArgument,
         "timestamp queries [" + std::to_string(first) + ", " + std::to_string(first + n) +
             ") are not available: were they written, and was the submission's fence waited on?");
  }
  check(result, "vkGetQueryPoolResults", "reading timestamp queries");
  const std::uint64_t mask = valid_mask(valid_bits_);
  for (std::uint64_t& t : ticks) t &= mask;
  return ticks;
}

std::optional<double> TimestampQueryPool::elapsed_ns(std::uint32_t begin, std::uint32_t end) const {
  if (!supported()) return std::nullopt;
  const std::uint64_t t0 = read_ticks(begin, 1).front();
  const std::uint64_t t1 = read_ticks(end, 1).front();
  const std::uint64_t ticks = (t1 - t0) & valid_mask(valid_bits_);  // Unsigned: wraps correctly.
  return static_cast<double>(ticks) * static_cast<double>(period_ns_);
}

}  // namespace vkc
