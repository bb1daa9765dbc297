#include "vk/testing.h"

#include <atomic>

namespace vkc::testing {
namespace {

std::atomic<int> g_pending_failures{0};

}  // namespace

void fail_next_allocations(int count) { g_pending_failures.store(count < 0 ? 0 : count); }

int pending_allocation_failures() { return g_pending_failures.load(); }

bool consume_allocation_failure() {
  int pending = g_pending_failures.load();
  while (pending > 0) {
    if (g_pending_failures.compare_exchange_weak(pending, pending - 1)) return true;
  }
  return false;
}

}  // namespace vkc::testing
