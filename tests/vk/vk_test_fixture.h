// Shared fixture for tests/vk: an instance with the Khronos validation layer
// (and synchronization validation), the default device (CCA_VK_DEVICE
// honoured), a command pool, and a check at TearDown that no validation
// warning or error was raised.
//
// Environment:
//   CCA_ALLOW_NO_VULKAN=1      skip (instead of fail) when no Vulkan device exists.
//   CCA_ALLOW_NO_VALIDATION=1  run without the layer (instead of failing) when it is missing.
#pragma once

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "vk/command_buffer.h"
#include "vk/command_pool.h"
#include "vk/device.h"
#include "vk/instance.h"

namespace vkc_test {

bool env_flag(const char* name);  // True when the variable is "1".

// Collects validation messages; shared by the messenger hook and the test.
class MessageLog {
 public:
  void add(const vkc::ValidationMessage& message);
  std::vector<std::string> take();  // Returns and clears.
  std::size_t size() const;

 private:
  mutable std::mutex mutex_;
  std::vector<std::string> messages_;
};

// Instance options used by every vk test: validation required (unless
// CCA_ALLOW_NO_VALIDATION=1), synchronization validation on, messages into `log`.
vkc::InstanceOptions test_instance_options(const std::shared_ptr<MessageLog>& log);

class VulkanTest : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;

  vkc::Instance& instance() { return *instance_; }
  vkc::Device& device() { return *device_; }
  vkc::CommandPool& pool() { return *pool_; }
  MessageLog& messages() { return *messages_; }
  const std::vector<std::string>& log_lines() const { return log_lines_; }
  // Ends the recording, submits it and waits for it to finish.
  void run_and_wait(vkc::CommandBuffer& cmd, const std::string& what);

  std::shared_ptr<MessageLog> messages_ = std::make_shared<MessageLog>();
  std::vector<std::string> log_lines_;
  // Destroyed in reverse order in TearDown: pool, device, instance.
  std::optional<vkc::Instance> instance_;
  std::optional<vkc::Device> device_;
  std::optional<vkc::CommandPool> pool_;
};

}  // namespace vkc_test
