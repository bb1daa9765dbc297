// Error paths: messages that name the call, result and purpose; fence
// timeouts; injected allocation failures; argument checks; and proof that
// the validation layer (and its synchronization validation) is really on.
#include <chrono>
#include <cstdint>
#include <string>

#include <gtest/gtest.h>

#include "reduce_interface.h"
#include "reduce_sum_spv.h"
#include "vk/buffer.h"
#include "vk/buffer_view.h"
#include "vk/command_buffer.h"
#include "vk/compute_pipeline.h"
#include "vk/descriptor_pool.h"
#include "vk/descriptor_set.h"
#include "vk/descriptor_set_layout.h"
#include "vk/error.h"
#include "vk/fence.h"
#include "vk/memory.h"
#include "vk/pipeline_layout.h"
#include "vk/shader_module.h"
#include "vk/testing.h"
#include "vk_test_fixture.h"

namespace {

bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

TEST(Error, CheckNamesCallResultAndPurpose) {
  try {
    vkc::check(VK_ERROR_OUT_OF_DEVICE_MEMORY, "vkCreateBuffer", "creating the SFI buffer");
    FAIL();
  } catch (const vkc::Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "vkCreateBuffer failed with VK_ERROR_OUT_OF_DEVICE_MEMORY while creating the SFI "
              "buffer (out of device memory)");
    EXPECT_EQ(e.kind(), vkc::ErrorKind::kOutOfDeviceMemory);
    EXPECT_TRUE(e.is_out_of_memory());
    EXPECT_EQ(e.result(), VK_ERROR_OUT_OF_DEVICE_MEMORY);
  }
  EXPECT_NO_THROW(vkc::check(VK_SUCCESS, "vkCreateBuffer", "anything"));
}

TEST(Error, KindsSeparateDeviceLostFromOutOfMemory) {
  EXPECT_EQ(vkc::kind_of(VK_ERROR_DEVICE_LOST), vkc::ErrorKind::kDeviceLost);
  EXPECT_EQ(vkc::kind_of(VK_ERROR_OUT_OF_HOST_MEMORY), vkc::ErrorKind::kOutOfHostMemory);
  EXPECT_EQ(vkc::kind_of(VK_ERROR_OUT_OF_DEVICE_MEMORY), vkc::ErrorKind::kOutOfDeviceMemory);
  EXPECT_EQ(vkc::kind_of(VK_TIMEOUT), vkc::ErrorKind::kTimeout);
  EXPECT_EQ(vkc::kind_of(VK_ERROR_UNKNOWN), vkc::ErrorKind::kOther);
  const vkc::Error lost(vkc::ErrorKind::kDeviceLost, VK_ERROR_DEVICE_LOST,
                        vkc::describe_failure(VK_ERROR_DEVICE_LOST, "vkQueueSubmit", "submitting the warp"));
  EXPECT_TRUE(lost.is_device_lost());
  EXPECT_FALSE(lost.is_out_of_memory());
  EXPECT_TRUE(contains(lost.what(), "VK_ERROR_DEVICE_LOST while submitting the warp (device lost"))
      << lost.what();
}

TEST(Error, ResultNames) {
  EXPECT_EQ(vkc::result_name(VK_ERROR_DEVICE_LOST), "VK_ERROR_DEVICE_LOST");
  EXPECT_EQ(vkc::result_name(VK_ERROR_OUT_OF_POOL_MEMORY), "VK_ERROR_OUT_OF_POOL_MEMORY");
  EXPECT_EQ(vkc::result_name(VK_TIMEOUT), "VK_TIMEOUT");
  EXPECT_EQ(vkc::result_name(static_cast<VkResult>(-12345)), "VkResult(-12345)");
}

TEST(Memory, FindMemoryTypeHonoursBitsRequiredAndPreferred) {
  VkPhysicalDeviceMemoryProperties props{};
  props.memoryTypeCount = 3;
  props.memoryTypes[0].propertyFlags = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
  props.memoryTypes[1].propertyFlags = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
  props.memoryTypes[2].propertyFlags = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT |
                                       VK_MEMORY_PROPERTY_HOST_CACHED_BIT;
  const VkMemoryPropertyFlags host = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
  EXPECT_EQ(vkc::find_memory_type(props, 0b111, host, VK_MEMORY_PROPERTY_HOST_CACHED_BIT), 2u);
  EXPECT_EQ(vkc::find_memory_type(props, 0b011, host, VK_MEMORY_PROPERTY_HOST_CACHED_BIT), 1u);
  EXPECT_EQ(vkc::find_memory_type(props, 0b001, host, 0), std::nullopt);
  EXPECT_EQ(vkc::find_memory_type(props, 0b110, 0, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT), 1u);
  EXPECT_EQ(vkc::align_up(17, 16), 32u);
  EXPECT_EQ(vkc::align_up(32, 16), 32u);
}

class ErrorPathTest : public vkc_test::VulkanTest {};

TEST_F(ErrorPathTest, FenceTimeoutSaysTheDeviceMayBeLost) {
  vkc::Fence never_submitted(device(), "never submitted");
  try {
    never_submitted.wait("a dispatch that never happened", std::chrono::milliseconds(2));
    FAIL() << "waiting on an unsubmitted fence returned";
  } catch (const vkc::Error& e) {
    EXPECT_EQ(e.kind(), vkc::ErrorKind::kTimeout);
    EXPECT_EQ(e.result(), VK_TIMEOUT);
    const std::string message = e.what();
    EXPECT_TRUE(contains(message, "vkWaitForFences timed out after 2 ms")) << message;
    EXPECT_TRUE(contains(message, "'never submitted'")) << message;
    EXPECT_TRUE(contains(message, "the device may be lost")) << message;
  }
  EXPECT_FALSE(never_submitted.is_signaled());
  vkc::Fence signaled(device(), "born signaled", true);
  EXPECT_NO_THROW(signaled.wait("nothing", std::chrono::milliseconds(0)));
  EXPECT_TRUE(signaled.is_signaled());
  signaled.reset();
  EXPECT_FALSE(signaled.is_signaled());
}

TEST_F(ErrorPathTest, InjectedAllocationFailureIsOutOfMemoryWithBytesAndName) {
  vkc::testing::ScopedAllocationFailures failures(1);
  try {
    vkc::Buffer doomed(device(), 4000012, vkc::kStorageBuffer, vkc::MemoryKind::kHostVisible, "sfi pixels");
    FAIL() << "the injected failure did not happen";
  } catch (const vkc::Error& e) {
    EXPECT_EQ(e.kind(), vkc::ErrorKind::kOutOfDeviceMemory);
    EXPECT_TRUE(e.is_out_of_memory());
    const std::string message = e.what();
    EXPECT_TRUE(contains(message, "vkAllocateMemory failed with VK_ERROR_OUT_OF_DEVICE_MEMORY")) << message;
    EXPECT_TRUE(contains(message, "allocating 4000012 bytes of host-visible memory for 'sfi pixels'"))
        << message;
    EXPECT_TRUE(contains(message, "injected")) << message;
  }
  EXPECT_EQ(vkc::testing::pending_allocation_failures(), 0);
  // The next allocation succeeds, and the VkBuffer of the failed one was not
  // leaked (validation would report it when the device is destroyed).
  vkc::Buffer fine(device(), 64, vkc::kStorageBuffer, vkc::MemoryKind::kDeviceLocal, "after the failure");
  EXPECT_NE(fine.handle(), VK_NULL_HANDLE);
}

TEST_F(ErrorPathTest, InjectedFailuresCountDown) {
  vkc::testing::ScopedAllocationFailures failures(2);
  auto make = [&] { return vkc::Buffer(device(), 16, vkc::kStorageBuffer, vkc::MemoryKind::kHostVisible, "b"); };
  EXPECT_THROW(make(), vkc::Error);
  EXPECT_EQ(vkc::testing::pending_allocation_failures(), 1);
  EXPECT_THROW(make(), vkc::Error);
  EXPECT_NO_THROW(make());
}

template <typename F>
std::string invalid_argument_message(F&& f) {
  try {
    f();
  } catch (const vkc::Error& e) {
    EXPECT_EQ(e.kind(), vkc::ErrorKind::kInvalidArgument) << e.what();
    return e.what();
  }
  return "no error";
}

TEST_F(ErrorPathTest, ArgumentsAreCheckedBeforeVulkanSeesThem) {
  vkc::Device& dev = device();
  vkc::Buffer texels(dev, 256, vkc::kUniformTexelBuffer, vkc::MemoryKind::kHostVisible, "texels");
  const VkDeviceSize alignment = dev.limits().minTexelBufferOffsetAlignment;
  if (alignment > 1) {
    EXPECT_TRUE(contains(invalid_argument_message([&] {
      vkc::BufferView(dev, texels, VK_FORMAT_R32_SFLOAT, "misaligned", alignment / 2);
    }), "multiple of minTexelBufferOffsetAlignment"));
  }
  vkc::Buffer storage(dev, 256, vkc::kStorageBuffer, vkc::MemoryKind::kDeviceLocal, "storage only");
  EXPECT_TRUE(contains(invalid_argument_message([&] {
    vkc::BufferView(dev, storage, VK_FORMAT_R32_SFLOAT, "no texel usage");
  }), "neither texel-buffer usage"));
  EXPECT_TRUE(contains(invalid_argument_message([&] { (void)storage.bytes(); }), "not host-visible"));
  EXPECT_TRUE(contains(invalid_argument_message([&] {
    vkc::Buffer(dev, 0, vkc::kStorageBuffer, vkc::MemoryKind::kHostVisible, "empty");
  }), "'empty' has size 0"));

  vkc::DescriptorSetLayout set_layout(dev, {{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}}, "one ssbo");
  vkc::PipelineLayout layout(dev, set_layout, 8, "8 push bytes");
  vkc::CommandBuffer cmd(dev, pool(), "never submitted");
  cmd.begin();
  EXPECT_TRUE(contains(invalid_argument_message([&] {
    const std::uint32_t too_much[4] = {};
    cmd.push_constants(layout, too_much);
  }), "do not fit the layout's 8-byte range"));
  EXPECT_TRUE(contains(invalid_argument_message([&] { cmd.dispatch(0); }), "maxComputeWorkGroupCount"));
  EXPECT_TRUE(contains(invalid_argument_message([&] {
    cmd.buffer_barrier(storage, vkc::kComputeWrite, vkc::kComputeRead, "");
  }), "must say what it orders"));
  cmd.end();
}

TEST_F(ErrorPathTest, ValidationLayerReportsMisuse) {
  if (!instance().validation_enabled()) GTEST_SKIP() << "running without validation (CCA_ALLOW_NO_VALIDATION=1)";
  vkc::DescriptorSetLayout set_layout(device(), {{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}}, "one ssbo");
  vkc::PipelineLayout layout(device(), set_layout, 8, "8 push bytes");
  vkc::CommandBuffer cmd(device(), pool(), "misused");
  cmd.begin();
  // Bypasses vkc's own check: 16 bytes into an 8-byte push-constant range.
  const std::uint32_t too_much[4] = {};
  vkCmdPushConstants(cmd.handle(), layout.handle(), VK_SHADER_STAGE_COMPUTE_BIT, 0, 16, too_much);
  cmd.end();
  const auto seen = messages().take();
  ASSERT_FALSE(seen.empty()) << "the validation layer did not report an out-of-range push";
  EXPECT_TRUE(contains(seen.front(), "vkCmdPushConstants")) << seen.front();
}

TEST_F(ErrorPathTest, SynchronizationValidationCatchesAMissingBarrier) {
  if (!instance().validation_enabled()) GTEST_SKIP() << "running without validation (CCA_ALLOW_NO_VALIDATION=1)";
  vkc::Device& dev = device();
  vkc::DescriptorSetLayout set_layout(
      dev, {{REDUCE_BINDING_IN, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}, {REDUCE_BINDING_OUT, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}},
      "reduce set layout");
  vkc::PipelineLayout layout(dev, set_layout, sizeof(ReducePush), "reduce layout");
  vkc::ShaderModule shader(dev, reduce_sum_spv, "reduce_sum.comp");
  const vkc::SpecConstant wg[] = {vkc::SpecConstant::u32(REDUCE_SPEC_WORKGROUP_SIZE, 64)};
  vkc::ComputePipeline pipeline(dev, layout, shader, wg, "reduce");
  vkc::DescriptorPool descriptors(dev, 2, {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 4}}, "pool");
  vkc::Buffer a(dev, 1024 * sizeof(float), vkc::kStorageBuffer, vkc::MemoryKind::kHostVisible, "a");
  vkc::Buffer b(dev, 16 * sizeof(float), vkc::kStorageBuffer, vkc::MemoryKind::kHostVisible, "b");
  vkc::Buffer c(dev, sizeof(float), vkc::kStorageBuffer, vkc::MemoryKind::kHostVisible, "c");
  vkc::DescriptorSet first(dev, descriptors, set_layout, "a to b");
  first.write_storage_buffer(REDUCE_BINDING_IN, a);
  first.write_storage_buffer(REDUCE_BINDING_OUT, b);
  vkc::DescriptorSet second(dev, descriptors, set_layout, "b to c");
  second.write_storage_buffer(REDUCE_BINDING_IN, b);
  second.write_storage_buffer(REDUCE_BINDING_OUT, c);
  vkc::CommandBuffer cmd(dev, pool(), "missing barrier");
  cmd.begin();
  cmd.bind_pipeline(pipeline);
  cmd.bind_descriptor_set(layout, first);
  cmd.push_constants(layout, ReducePush{1024});
  cmd.dispatch(16);
  // Deliberately no barrier: the second dispatch reads b while the first may still write it.
  cmd.bind_descriptor_set(layout, second);
  cmd.push_constants(layout, ReducePush{16});
  cmd.dispatch(1);
  cmd.end();
  const auto seen = messages().take();
  ASSERT_FALSE(seen.empty()) << "synchronization validation did not report the missing barrier";
  EXPECT_TRUE(contains(seen.front(), "SYNC-HAZARD-READ")) << seen.front();
}

}  // namespace
