#include "backend_test_fixture.h"

#include "test_data.h"
#include "vk/error.h"
#include "vk/physical_device.h"

#include <cmath>
#include <iostream>
#include <numbers>

namespace face::testing {

void VulkanBackendTest::SetUp() {
  // A bare instance to ask whether there is any device at all.
  try {
    vkc::InstanceOptions probe;
    probe.log = [](std::string_view) {};
    const vkc::Instance instance(probe);
    if (!vkc::list_devices(instance).empty()) return;
  } catch (const vkc::Error& e) {
    if (e.result() != VK_ERROR_INCOMPATIBLE_DRIVER) throw;
  }
  if (vkc_test::env_flag("CCA_ALLOW_NO_VULKAN")) GTEST_SKIP() << "no Vulkan device found (CCA_ALLOW_NO_VULKAN=1)";
  GTEST_FAIL() << "no Vulkan device found: install mesa-vulkan-drivers (lavapipe) or set CCA_ALLOW_NO_VULKAN=1 to skip";
}

void VulkanBackendTest::TearDown() {
  const auto remaining = messages_->take();
  for (const std::string& m : remaining) ADD_FAILURE() << "validation message: " << m;
  EXPECT_TRUE(remaining.empty()) << remaining.size() << " validation message(s); see above";
}

VulkanBackendOptions VulkanBackendTest::options() const {
  VulkanBackendOptions o;
  o.validation = true;
  o.synchronization_validation = true;
  o.on_validation_message = [log = messages_](const vkc::ValidationMessage& m) { log->add(m); };
  o.log = [lines = log_lines_](std::string_view line) {
    lines->emplace_back(line);
    std::cerr << "[vkc] " << line << '\n';
  };
  return o;
}

std::unique_ptr<VulkanBackend> VulkanBackendTest::make_backend(std::shared_ptr<const SfiLayouts> layouts) const {
  return make_backend(std::move(layouts), options());
}

std::unique_ptr<VulkanBackend> VulkanBackendTest::make_backend(std::shared_ptr<const SfiLayouts> layouts,
                                                               const VulkanBackendOptions& o) const {
  return make_vulkan_backend(std::move(layouts), o);
}

std::shared_ptr<const SfiLayouts> test_layouts() {
  static const std::shared_ptr<const SfiLayouts> layouts = SfiLayouts::build(candide());
  return layouts;
}

State gentle_motion(const State& rest, int frame, float phase, bool lively) {
  const float t = static_cast<float>(frame) / 25.0f;
  constexpr float k2pi = 2.0f * std::numbers::pi_v<float>;
  State b = rest;
  b[kRy] = 15.0f * std::sin(k2pi * t / 2.4f + phase);
  b[kRx] = 6.0f * std::sin(k2pi * t / 3.1f + 0.5f + phase);
  b[kTx] += 0.08f * std::sin(k2pi * t / 3.3f + phase);
  b[kBrowLowerer] = 0.1f * std::sin(k2pi * t / 1.9f + phase);
  if (lively) {
    b[kRz] = 5.0f * std::sin(k2pi * t / 2.7f + 1.0f);
    b[kTy] += 0.05f * std::sin(k2pi * t / 2.9f + 2.0f);
    b[kTz] *= 1.0f + 0.04f * std::sin(k2pi * t / 4.0f);
    b[kEyesClosed] = 0.5f * std::exp(-std::pow((t - 1.2f) / 0.08f, 2.0f));
  }
  return b;
}

State demanding_motion(const State& rest, int frame) {
  const float t = static_cast<float>(frame) / 25.0f;
  constexpr float k2pi = 2.0f * std::numbers::pi_v<float>;
  State b = rest;
  b[kRy] = 35.0f * std::sin(k2pi * t / 4.0f);
  b[kRx] = 8.0f * std::sin(k2pi * t / 3.1f + 0.5f);
  b[kRz] = 5.0f * std::sin(k2pi * t / 2.7f + 1.0f);
  b[kTx] += 0.1f * std::sin(k2pi * t / 3.3f);
  b[kJawDrop] = 0.25f * (1.0f - std::cos(k2pi * t / 2.0f));
  b[kMouthStretch] = 0.3f * std::sin(k2pi * t / 2.2f);
  b[kOuterBrowRaiser] = 0.3f * (1.0f - std::cos(k2pi * t / 1.9f));
  b[kUpperLipRaiser] = 0.3f * std::sin(k2pi * t / 1.7f + 1.0f);
  b[kLipCornerDepressor] = 0.3f * std::sin(k2pi * t / 2.3f + 2.0f);
  b[kBrowLowerer] = 0.3f * std::sin(k2pi * t / 2.9f);
  b[kEyesClosed] = 0.6f * std::exp(-std::pow((t - 1.2f) / 0.1f, 2.0f));
  return b;
}

}  // namespace face::testing
