// Device listing and the explicit, logged device choice.
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "vk/error.h"
#include "vk/physical_device.h"
#include "vk_test_fixture.h"

#include "../src/scoped_env.h"

namespace {

using vkc::DeviceInfo;

DeviceInfo fake(std::uint32_t index, const char* name, VkPhysicalDeviceType type) {
  DeviceInfo info;
  info.index = index;
  info.name = name;
  info.type = type;
  info.api_version = VK_API_VERSION_1_3;
  info.has_compute_queue = true;
  return info;
}

const std::vector<DeviceInfo> kFakeDevices = {
    fake(0, "llvmpipe (LLVM 15.0.6, 256 bits)", VK_PHYSICAL_DEVICE_TYPE_CPU),
    fake(1, "Intel(R) UHD Graphics 620", VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU),
    fake(2, "NVIDIA GeForce RTX 3060", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU),
    fake(3, "Virtio-GPU Venus", VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU),
};

using face::testing::ScopedEnv;

std::string error_of(const std::vector<DeviceInfo>& devices, const char* selector) {
  try {
    vkc::choose_device(devices, selector);
  } catch (const vkc::Error& e) {
    EXPECT_EQ(e.kind(), vkc::ErrorKind::kNotFound) << e.what();
    return e.what();
  }
  return "no error";
}

TEST(ChooseDevice, PrefersDiscreteThenIntegratedThenVirtualThenCpu) {
  EXPECT_EQ(vkc::choose_device(kFakeDevices, ""), 2u);
  std::vector<DeviceInfo> no_discrete = {kFakeDevices[0], kFakeDevices[1], kFakeDevices[3]};
  EXPECT_EQ(no_discrete[vkc::choose_device(no_discrete, "")].index, 1u);
  std::vector<DeviceInfo> virtual_and_cpu = {kFakeDevices[0], kFakeDevices[3]};
  EXPECT_EQ(virtual_and_cpu[vkc::choose_device(virtual_and_cpu, "")].index, 3u);
}

TEST(ChooseDevice, SkipsUnusableDevicesByDefault) {
  std::vector<DeviceInfo> devices = kFakeDevices;
  devices[2].api_version = VK_API_VERSION_1_0;  // The discrete GPU is too old.
  devices[1].has_compute_queue = false;
  EXPECT_EQ(vkc::choose_device(devices, ""), 3u);
}

TEST(ChooseDevice, SelectsByIndexOrCaseInsensitiveNameSubstring) {
  EXPECT_EQ(vkc::choose_device(kFakeDevices, "0"), 0u);
  EXPECT_EQ(vkc::choose_device(kFakeDevices, "3"), 3u);
  EXPECT_EQ(vkc::choose_device(kFakeDevices, "LLVMpipe"), 0u);
  EXPECT_EQ(vkc::choose_device(kFakeDevices, "rtx"), 2u);
}

TEST(ChooseDevice, UnknownNameSaysWhatIsAvailable) {
  const std::string message = error_of(kFakeDevices, "Radeon");
  EXPECT_NE(message.find("device 'Radeon' not found; available: #0 llvmpipe"), std::string::npos)
      << message;
  EXPECT_NE(message.find("#2 NVIDIA GeForce RTX 3060 [discrete"), std::string::npos) << message;
  EXPECT_NE(error_of(kFakeDevices, "7").find("device '7' not found"), std::string::npos);
}

TEST(ChooseDevice, EmptyListSaysNoDeviceFound) {
  EXPECT_EQ(error_of({}, ""), "no Vulkan device found");
  EXPECT_EQ(error_of({}, "llvmpipe"), "no Vulkan device found");
}

TEST(ChooseComputeQueueFamily, PrefersTimestampsThenComputeOnly) {
  VkQueueFamilyProperties graphics{VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT, 1, 64, {1, 1, 1}};
  VkQueueFamilyProperties compute_only{VK_QUEUE_COMPUTE_BIT, 2, 64, {1, 1, 1}};
  VkQueueFamilyProperties compute_no_timer{VK_QUEUE_COMPUTE_BIT, 2, 0, {1, 1, 1}};
  VkQueueFamilyProperties transfer{VK_QUEUE_TRANSFER_BIT, 1, 64, {1, 1, 1}};
  EXPECT_EQ(vkc::choose_compute_queue_family({graphics, compute_only}), 1u);
  EXPECT_EQ(vkc::choose_compute_queue_family({compute_no_timer, graphics}), 1u);
  EXPECT_EQ(vkc::choose_compute_queue_family({transfer}), std::nullopt);
}

class DeviceTest : public vkc_test::VulkanTest {};

TEST_F(DeviceTest, ListingFindsLavapipe) {
  const auto devices = vkc::list_devices(instance());
  bool found = false;
  for (const auto& d : devices) {
    std::cerr << "  " << d.describe() << '\n';
    if (d.type == VK_PHYSICAL_DEVICE_TYPE_CPU && d.name.find("llvmpipe") != std::string::npos) {
      found = true;
      EXPECT_TRUE(d.usable());
      EXPECT_GE(d.api_version, VK_API_VERSION_1_1);
      EXPECT_EQ(d.driver_name, "llvmpipe");
      EXPECT_NE(d.driver_info.find("Mesa"), std::string::npos) << d.driver_info;
    }
  }
  EXPECT_TRUE(found) << "lavapipe (mesa-vulkan-drivers) not among " << devices.size() << " devices";
}

TEST_F(DeviceTest, ChoiceIsLogged) {
  ASSERT_FALSE(log_lines().empty());
  EXPECT_NE(log_lines().back().find("device: #"), std::string::npos) << log_lines().back();
  EXPECT_NE(log_lines().back().find(" chosen by "), std::string::npos) << log_lines().back();
}

TEST_F(DeviceTest, SelectsByNameFromArgumentAndEnvironment) {
  std::vector<std::string> lines;
  vkc::DeviceSelection by_name{"llvmpipe", true, [&](std::string_view l) { lines.emplace_back(l); }};
  EXPECT_NE(vkc::select_physical_device(instance(), by_name).info.name.find("llvmpipe"),
            std::string::npos);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_NE(lines[0].find("chosen by selector 'llvmpipe'"), std::string::npos) << lines[0];

  ScopedEnv env(vkc::kDeviceEnvVar, "LLVMPIPE");
  vkc::DeviceSelection from_env{"", true, [&](std::string_view l) { lines.emplace_back(l); }};
  EXPECT_NE(vkc::select_physical_device(instance(), from_env).info.name.find("llvmpipe"),
            std::string::npos);
  EXPECT_NE(lines.back().find("chosen by CCA_VK_DEVICE='LLVMPIPE'"), std::string::npos)
      << lines.back();
}

TEST_F(DeviceTest, ArgumentOverridesEnvironment) {
  ScopedEnv env(vkc::kDeviceEnvVar, "no-such-gpu");
  vkc::DeviceSelection by_name{"llvmpipe", true, [](std::string_view) {}};
  EXPECT_NE(vkc::select_physical_device(instance(), by_name).info.name.find("llvmpipe"),
            std::string::npos);
  vkc::DeviceSelection ignore_env{"", false, [](std::string_view) {}};
  EXPECT_NO_THROW(vkc::select_physical_device(instance(), ignore_env));
}

TEST_F(DeviceTest, NonexistentNameGivesClearError) {
  ScopedEnv env(vkc::kDeviceEnvVar, "no-such-gpu");
  try {
    vkc::select_physical_device(instance(), {"", true, [](std::string_view) {}});
    FAIL() << "selected a device for 'no-such-gpu'";
  } catch (const vkc::Error& e) {
    const std::string message = e.what();
    EXPECT_EQ(e.kind(), vkc::ErrorKind::kNotFound);
    EXPECT_NE(message.find("device 'no-such-gpu' not found; available: #0 "), std::string::npos)
        << message;
    EXPECT_NE(message.find("llvmpipe"), std::string::npos) << message;
  }
}

TEST_F(DeviceTest, LavapipeQuirksAndProperties) {
  const vkc::PhysicalDevice& pd = device().physical();
  if (pd.info.name.find("llvmpipe") == std::string::npos) GTEST_SKIP() << "not on lavapipe";
  EXPECT_TRUE(device().quirks().is_software_rasterizer);
  EXPECT_FALSE(device().quirks().is_virtual_gpu);
  EXPECT_GT(device().timestamp_valid_bits(), 0u);
  EXPECT_FALSE(device().quirks().no_compute_timestamps);
  EXPECT_GT(pd.subgroup.subgroupSize, 0u);
  std::cerr << "  " << pd.info.describe() << ", subgroup size " << pd.subgroup.subgroupSize
            << ", timestampPeriod " << pd.properties.limits.timestampPeriod << " ns, "
            << device().timestamp_valid_bits() << " valid bits, maxTexelBufferElements "
            << pd.properties.limits.maxTexelBufferElements << '\n';
}

TEST(Quirks, DetectedFromProperties) {
  VkPhysicalDeviceProperties properties{};
  properties.deviceType = VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU;
  std::snprintf(properties.deviceName, sizeof properties.deviceName, "%s", "NVIDIA H100");
  const vkc::Quirks gpu = vkc::detect_quirks(properties, "NVIDIA", 64);
  EXPECT_FALSE(gpu.is_software_rasterizer);
  EXPECT_EQ(gpu.describe(), "none");
  const vkc::Quirks no_timer = vkc::detect_quirks(properties, "NVIDIA", 0);
  EXPECT_TRUE(no_timer.no_compute_timestamps);
  properties.deviceType = VK_PHYSICAL_DEVICE_TYPE_CPU;
  EXPECT_TRUE(vkc::detect_quirks(properties, "llvmpipe", 64).is_software_rasterizer);
}

}  // namespace
