// Fault injection for tests: make the next N device-memory allocations fail
// as if vkAllocateMemory had returned VK_ERROR_OUT_OF_DEVICE_MEMORY, so code
// above vk/ can test its out-of-memory path on any driver. Process-wide and
// thread-safe; each failed allocation consumes one.
#pragma once

namespace vkc::testing {

void fail_next_allocations(int count);
int pending_allocation_failures();

// Used by DeviceMemory: true (and one fewer pending) when this allocation
// must fail.
bool consume_allocation_failure();

// Clears pending failures when it goes out of scope, so a test that throws
// early cannot poison the next one.
class ScopedAllocationFailures {
 public:
  explicit ScopedAllocationFailures(int count) { fail_next_allocations(count); }
  ~ScopedAllocationFailures() { fail_next_allocations(0); }
  ScopedAllocationFailures(const ScopedAllocationFailures&) = delete;
  ScopedAllocationFailures& operator=(const ScopedAllocationFailures&) = delete;
};

}  // namespace vkc::testing
