// Fault injection for tests, so code above vk/ can test its failure paths on
// any driver:
//  - the next N device-memory allocations fail as if vkAllocateMemory had
//    returned VK_ERROR_OUT_OF_DEVICE_MEMORY;
//  - the next N fence waits report VK_ERROR_DEVICE_LOST, as a driver does
//    once the device is lost. The wait itself still runs first, so the work
//    it waited for has finished and nothing is freed under it.
// Process-wide and thread-safe; each injected failure consumes one.
#pragma once

namespace vkc::testing {

void fail_next_allocations(int count);
int pending_allocation_failures();
// Used by DeviceMemory: true (and one fewer pending) when this allocation
// must fail.
bool consume_allocation_failure();

void lose_device_at_next_waits(int count = 1);
int pending_device_losses();
// Used by Fence::wait: true (and one fewer pending) when this wait must
// report the device lost.
bool consume_device_loss();

// Clear pending failures when they go out of scope, so a test that throws
// early cannot poison the next one.
class ScopedAllocationFailures {
 public:
  explicit ScopedAllocationFailures(int count) { fail_next_allocations(count); }
  ~ScopedAllocationFailures() { fail_next_allocations(0); }
  ScopedAllocationFailures(const ScopedAllocationFailures&) = delete;
  ScopedAllocationFailures& operator=(const ScopedAllocationFailures&) = delete;
};

class ScopedDeviceLoss {
 public:
  explicit ScopedDeviceLoss(int count = 1) { lose_device_at_next_waits(count); }
  ~ScopedDeviceLoss() { lose_device_at_next_waits(0); }
  ScopedDeviceLoss(const ScopedDeviceLoss&) = delete;
  ScopedDeviceLoss& operator=(const ScopedDeviceLoss&) = delete;
};

}  // namespace vkc::testing
