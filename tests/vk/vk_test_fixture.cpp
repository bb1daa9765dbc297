#include "vk_test_fixture.h"

#include <cstdlib>
#include <cstring>
#include <iostream>

#include "vk/error.h"
#include "vk/fence.h"
#include "vk/physical_device.h"

namespace vkc_test {

bool env_flag(const char* name) {
  const char* value = std::getenv(name);
  return value && std::strcmp(value, "1") == 0;
}

void MessageLog::add(const vkc::ValidationMessage& message) {
  std::lock_guard lock(mutex_);
  messages_.push_back(message.id_name + ": " + message.text);
}

std::vector<std::string> MessageLog::take() {
  std::lock_guard lock(mutex_);
  return std::exchange(messages_, {});
}

std::size_t MessageLog::size() const {
  std::lock_guard lock(mutex_);
  return messages_.size();
}

vkc::InstanceOptions test_instance_options(const std::shared_ptr<MessageLog>& log) {
  vkc::InstanceOptions options;
  options.application_name = "cca vk tests";
  options.validation = env_flag("CCA_ALLOW_NO_VALIDATION") ? vkc::Validation::kIfAvailable
                                                           : vkc::Validation::kRequired;
  options.synchronization_validation = true;
  options.on_message = [log](const vkc::ValidationMessage& m) { log->add(m); };
  return options;
}

void VulkanTest::SetUp() {
  try {
    instance_.emplace(test_instance_options(messages_));
  } catch (const vkc::Error& e) {
    if (e.result() == VK_ERROR_INCOMPATIBLE_DRIVER) {
      if (env_flag("CCA_ALLOW_NO_VULKAN")) {
        GTEST_SKIP() << "no Vulkan device found (CCA_ALLOW_NO_VULKAN=1): " << e.what();
      }
      GTEST_FAIL() << "no Vulkan device found: " << e.what()
                   << "\n(install mesa-vulkan-drivers for lavapipe, or set CCA_ALLOW_NO_VULKAN=1 "
                      "to skip)";
    }
    GTEST_FAIL() << e.what()
                 << "\n(set CCA_ALLOW_NO_VALIDATION=1 to run without the validation layer, "
                    "CCA_ALLOW_NO_VULKAN=1 to skip without a Vulkan driver)";
  }
  const auto devices = vkc::list_devices(*instance_);
  if (devices.empty()) {
    if (env_flag("CCA_ALLOW_NO_VULKAN")) GTEST_SKIP() << "no Vulkan device found (CCA_ALLOW_NO_VULKAN=1)";
    GTEST_FAIL() << "no Vulkan device found: install mesa-vulkan-drivers (lavapipe) or set "
                    "CCA_ALLOW_NO_VULKAN=1 to skip";
  }
  vkc::DeviceSelection selection;
  selection.log = [this](std::string_view line) {
    log_lines_.emplace_back(line);
    std::cerr << "[vkc] " << line << '\n';
  };
  device_.emplace(*instance_, vkc::select_physical_device(*instance_, selection));
  pool_.emplace(*device_, "test command pool");
}

void VulkanTest::run_and_wait(vkc::CommandBuffer& cmd, const std::string& what) {
  cmd.end();
  const vkc::Fence fence(device(), what + " done");
  device().submit(cmd, fence, what);
  fence.wait(what);
}

void VulkanTest::TearDown() {
  pool_.reset();
  device_.reset();
  instance_.reset();  // Leaks and misuse are reported while destroying.
  const auto remaining = messages_->take();
  if (IsSkipped() || HasFatalFailure()) {
    // SetUp gave up (e.g. no driver); the loader's messages are context, not a second failure.
    for (const std::string& m : remaining) std::cerr << "[vkc test] message: " << m << '\n';
    return;
  }
  for (const std::string& m : remaining) ADD_FAILURE() << "validation message: " << m;
  EXPECT_TRUE(remaining.empty()) << remaining.size() << " validation message(s); see above";
}

}  // namespace vkc_test
