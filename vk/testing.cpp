#include "vk/testing.h"

#include <atomic>

namespace vkc::testing {
namespace {

std::atomic<int> g_allocation_failures{0};
std::atomic<int> g_device_losses{0};

void arm(std::atomic<int>& pending, int count) { pending.store(count < 0 ? 0 : count); }

bool consume(std::atomic<int>& pending) {
  int left = pending.load();
  while (left > 0) {
    if (pending.compare_exchange_weak(left, left - 1)) return true;
  }
  return false;
}

}  // namespace

void fail_next_allocations(int count) { arm(g_allocation_failures, count); }
int pending_allocation_failures() { return g_allocation_failures.load(); }
bool consume_allocation_failure() { return consume(g_allocation_failures); }

void lose_device_at_next_waits(int count) { arm(g_device_losses, count); }
int pending_device_losses() { return g_device_losses.load(); }
bool consume_device_loss() { return consume(g_device_losses); }

}  // namespace vkc::testing
