#pragma once
// Fixture for the Vulkan backend tests: every backend made here runs with
// the Khronos validation layer and its synchronization validation, and any
// warning or error it reports fails the test at TearDown (the MessageLog of
// tests/vk/vk_test_fixture.h). Without any Vulkan device the test fails,
// or is skipped when CCA_ALLOW_NO_VULKAN=1.

#include "backend/vulkan/vulkan_backend.h"
#include "sfi/sfi_sampler.h"
#include "vk_test_fixture.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

namespace face::testing {

class VulkanBackendTest : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;

  // Validation and synchronization validation on, messages into messages().
  VulkanBackendOptions options() const;
  std::unique_ptr<VulkanBackend> make_backend(std::shared_ptr<const SfiLayouts> layouts) const;
  std::unique_ptr<VulkanBackend> make_backend(std::shared_ptr<const SfiLayouts> layouts,
                                              const VulkanBackendOptions& options) const;
  vkc_test::MessageLog& messages() { return *messages_; }
  const std::vector<std::string>& log_lines() const { return *log_lines_; }

 private:
  std::shared_ptr<vkc_test::MessageLog> messages_ = std::make_shared<vkc_test::MessageLog>();
  std::shared_ptr<std::vector<std::string>> log_lines_ = std::make_shared<std::vector<std::string>>();
};

// The three paper SFIs of the test model, built once.
std::shared_ptr<const SfiLayouts> test_layouts();

// A face turning, nodding and frowning gently about `rest` at 25 fps (each
// stream its own `phase`); `lively` adds a roll, a vertical and a depth sway
// and a blink at 1.2 s.
State gentle_motion(const State& rest, int frame, float phase, bool lively);

// A face turning to ±35° of yaw and back within 4 s while the jaw opens to
// 0.5 and closes again, the lips stretch and the brows rise: beyond the
// training's ±20°, with the mouth opening onto a cavity Candide has no
// triangles for.
State demanding_motion(const State& rest, int frame);

}  // namespace face::testing
