// Move semantics of every RAII type: copies are impossible, moves are
// noexcept, a moved-from object holds no handle and destroying it (or
// move-assigning over a live object) never double-destroys. The validation
// layer checks the destroys; the fixture fails on any message.
#include <type_traits>
#include <utility>

#include <gtest/gtest.h>

#include "reduce_interface.h"
#include "reduce_sum_spv.h"
#include "vk/buffer.h"
#include "vk/buffer_view.h"
#include "vk/command_buffer.h"
#include "vk/command_pool.h"
#include "vk/compute_pipeline.h"
#include "vk/descriptor_pool.h"
#include "vk/descriptor_set.h"
#include "vk/descriptor_set_layout.h"
#include "vk/device.h"
#include "vk/fence.h"
#include "vk/instance.h"
#include "vk/memory.h"
#include "vk/pipeline_layout.h"
#include "vk/query_pool.h"
#include "vk/shader_module.h"
#include "vk_test_fixture.h"

namespace {

template <typename T>
constexpr bool kMoveOnly = !std::is_copy_constructible_v<T> && !std::is_copy_assignable_v<T> &&
                           std::is_nothrow_move_constructible_v<T> &&
                           std::is_nothrow_move_assignable_v<T> &&
                           std::is_nothrow_default_constructible_v<T>;

static_assert(kMoveOnly<vkc::Instance>);
static_assert(kMoveOnly<vkc::Device>);
static_assert(kMoveOnly<vkc::DeviceMemory>);
static_assert(kMoveOnly<vkc::Buffer>);
static_assert(kMoveOnly<vkc::BufferView>);
static_assert(kMoveOnly<vkc::ShaderModule>);
static_assert(kMoveOnly<vkc::DescriptorSetLayout>);
static_assert(kMoveOnly<vkc::PipelineLayout>);
static_assert(kMoveOnly<vkc::ComputePipeline>);
static_assert(kMoveOnly<vkc::DescriptorPool>);
static_assert(kMoveOnly<vkc::DescriptorSet>);
static_assert(kMoveOnly<vkc::CommandPool>);
static_assert(kMoveOnly<vkc::CommandBuffer>);
static_assert(kMoveOnly<vkc::Fence>);
static_assert(kMoveOnly<vkc::TimestampQueryPool>);

// Moves `a` into a new object, then move-assigns `b` over it (destroying
// what it held), and checks the moved-from objects are empty.
template <typename T>
void exercise_moves(T a, T b) {
  const auto a_handle = a.handle();
  const auto b_handle = b.handle();
  ASSERT_NE(a_handle, VK_NULL_HANDLE);
  ASSERT_NE(b_handle, VK_NULL_HANDLE);
  T moved(std::move(a));
  EXPECT_EQ(moved.handle(), a_handle);
  EXPECT_EQ(a.handle(), VK_NULL_HANDLE);  // NOLINT(bugprone-use-after-move): that is the test.
  moved = std::move(b);  // Destroys a_handle exactly once.
  EXPECT_EQ(moved.handle(), b_handle);
  EXPECT_EQ(b.handle(), VK_NULL_HANDLE);  // NOLINT(bugprone-use-after-move)
  T& alias = moved;
  moved = std::move(alias);  // Self-move keeps the object.
  EXPECT_EQ(moved.handle(), b_handle);
}

class RaiiTest : public vkc_test::VulkanTest {};

TEST_F(RaiiTest, EveryObjectKindMovesWithoutDoubleDestroy) {
  vkc::Device& dev = device();
  auto buffer = [&](const char* name) {
    return vkc::Buffer(dev, 256, vkc::kStorageBuffer | vkc::kUniformTexelBuffer, vkc::MemoryKind::kHostVisible, name);
  };
  exercise_moves(buffer("a"), buffer("b"));
  vkc::Buffer texels = buffer("texels");
  exercise_moves(vkc::BufferView(dev, texels, VK_FORMAT_R32_SFLOAT, "a"),
                 vkc::BufferView(dev, texels, VK_FORMAT_R8_UNORM, "b"));
  exercise_moves(vkc::ShaderModule(dev, reduce_sum_spv, "a"), vkc::ShaderModule(dev, reduce_sum_spv, "b"));
  auto set_layout = [&](const char* name) {
    return vkc::DescriptorSetLayout(dev, {{REDUCE_BINDING_IN, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
                                          {REDUCE_BINDING_OUT, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}}, name);
  };
  exercise_moves(set_layout("a"), set_layout("b"));
  vkc::DescriptorSetLayout layout_of_sets = set_layout("sets");
  exercise_moves(vkc::PipelineLayout(dev, layout_of_sets, sizeof(ReducePush), "a"),
                 vkc::PipelineLayout(dev, layout_of_sets, 0, "b"));
  vkc::PipelineLayout layout(dev, layout_of_sets, sizeof(ReducePush), "layout");
  vkc::ShaderModule shader(dev, reduce_sum_spv, "shader");
  const vkc::SpecConstant wg64[] = {vkc::SpecConstant::u32(REDUCE_SPEC_WORKGROUP_SIZE, 64)};
  const vkc::SpecConstant wg32[] = {vkc::SpecConstant::u32(REDUCE_SPEC_WORKGROUP_SIZE, 32)};
  exercise_moves(vkc::ComputePipeline(dev, layout, shader, wg64, "a"),
                 vkc::ComputePipeline(dev, layout, shader, wg32, "b"));
  const std::vector<VkDescriptorPoolSize> sizes = {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 8}};
  exercise_moves(vkc::DescriptorPool(dev, 2, sizes, "a"), vkc::DescriptorPool(dev, 2, sizes, "b"));
  vkc::DescriptorPool descriptors(dev, 4, sizes, "descriptors");
  exercise_moves(vkc::DescriptorSet(dev, descriptors, layout_of_sets, "a"),
                 vkc::DescriptorSet(dev, descriptors, layout_of_sets, "b"));
  exercise_moves(vkc::CommandPool(dev, "a"), vkc::CommandPool(dev, "b"));
  exercise_moves(vkc::CommandBuffer(dev, pool(), "a"), vkc::CommandBuffer(dev, pool(), "b"));
  exercise_moves(vkc::Fence(dev, "a"), vkc::Fence(dev, "b", true));
  exercise_moves(vkc::TimestampQueryPool(dev, 2, "a"), vkc::TimestampQueryPool(dev, 4, "b"));
}

TEST_F(RaiiTest, MovedBufferKeepsItsMappingAndName) {
  vkc::Buffer a(device(), 64, vkc::kStorageBuffer, vkc::MemoryKind::kHostVisible, "mapped");
  a.as<float>()[3] = 42.0f;
  vkc::Buffer b = std::move(a);
  EXPECT_EQ(b.as<float>()[3], 42.0f);
  EXPECT_EQ(b.name(), "mapped");
  EXPECT_FALSE(a.is_mapped());  // NOLINT(bugprone-use-after-move)
  vkc::Buffer empty;
  empty = std::move(b);
  EXPECT_EQ(empty.size(), 64u);
}

TEST_F(RaiiTest, DeviceAndInstanceMove) {
  // A second instance and device, moved around and destroyed in order.
  auto log = std::make_shared<vkc_test::MessageLog>();
  vkc::Instance first(vkc_test::test_instance_options(log));
  vkc::Instance instance = std::move(first);
  EXPECT_EQ(first.handle(), VK_NULL_HANDLE);  // NOLINT(bugprone-use-after-move)
  {
    const vkc::PhysicalDevice pd =
        vkc::select_physical_device(instance, {"", true, [](std::string_view) {}});
    vkc::Device c;  // Declared before the fence: devices outlive their objects.
    vkc::Device a(instance, pd);
    vkc::Device b = std::move(a);
    EXPECT_EQ(a.handle(), VK_NULL_HANDLE);  // NOLINT(bugprone-use-after-move)
    vkc::Fence fence(b, "on the moved device");
    c = std::move(b);  // Objects keep working: they hold the VkDevice, not the wrapper.
    EXPECT_NO_THROW(fence.reset());
    EXPECT_NE(c.handle(), VK_NULL_HANDLE);
    EXPECT_NE(c.queue(), VK_NULL_HANDLE);
  }  // fence, then c are destroyed; a and b are empty.
  vkc::Instance assigned;
  assigned = std::move(instance);
  EXPECT_NE(assigned.handle(), VK_NULL_HANDLE);
  assigned = vkc::Instance();  // Destroys the instance; its messages still reach `log`.
  for (const auto& m : log->take()) ADD_FAILURE() << "validation message: " << m;
}

TEST(DebugUtils, EverythingIsANoOpWithoutTheExtension) {
  const vkc::DebugUtils none;
  EXPECT_FALSE(none.enabled());
  none.set_object_name(VK_NULL_HANDLE, VK_OBJECT_TYPE_BUFFER, 1234, "ignored");
  none.begin_label(VK_NULL_HANDLE, "ignored");
  none.insert_label(VK_NULL_HANDLE, "ignored");
  none.end_label(VK_NULL_HANDLE);
}

TEST_F(RaiiTest, InstanceWithoutValidationHasNoLayer) {
  vkc::InstanceOptions options;
  options.validation = vkc::Validation::kOff;
  options.log = [](std::string_view) {};
  vkc::Instance plain(options);
  EXPECT_FALSE(plain.validation_enabled());
  EXPECT_GE(plain.api_version(), VK_API_VERSION_1_1);
  EXPECT_EQ(plain.message_count(), 0u);
}

}  // namespace
