// Compute shaders against CPU references: axpby (texel buffer + SSBO, spec
// constant workgroup size, push constants), a two-pass sum reduction with a
// barrier between the passes, timestamps, and staging copies.
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "axpby_interface.h"
#include "axpby_spv.h"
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
#include "matchers.h"
#include "vk/pipeline_layout.h"
#include "vk/query_pool.h"
#include "vk/shader_module.h"
#include "vk/transfer.h"
#include "vk_test_fixture.h"

namespace {

std::vector<float> random_floats(std::size_t n, float lo, float hi, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> dist(lo, hi);
  std::vector<float> v(n);
  for (float& x : v) x = dist(rng);
  return v;
}

void copy_to(const vkc::Buffer& buffer, const std::vector<float>& values) {
  auto mapped = buffer.as<float>();
  std::copy(values.begin(), values.end(), mapped.begin());
}

class ComputeTest : public vkc_test::VulkanTest {};

struct AxpbyCase {
  std::uint32_t n;
  std::uint32_t workgroup_size;
};

class AxpbyTest : public vkc_test::VulkanTest, public ::testing::WithParamInterface<AxpbyCase> {};

TEST_P(AxpbyTest, MatchesCpuReference) {
  const auto [n, workgroup_size] = GetParam();
  const std::uint32_t seed = 1234 + n;
  const AxpbyPush push{1.5f, -0.75f, n};
  const std::vector<float> x = random_floats(n, -1.0f, 1.0f, seed);
  const std::vector<float> z = random_floats(n, -1.0f, 1.0f, seed + 1);
  const VkDeviceSize bytes = n * sizeof(float);

  vkc::Device& dev = device();
  vkc::Buffer x_buffer(dev, bytes, vkc::kUniformTexelBuffer, vkc::MemoryKind::kHostVisible, "axpby x");
  vkc::Buffer z_buffer(dev, bytes, vkc::kStorageBuffer, vkc::MemoryKind::kHostVisible, "axpby z");
  vkc::Buffer y_buffer(dev, bytes, vkc::kStorageBuffer, vkc::MemoryKind::kHostVisible, "axpby y");
  copy_to(x_buffer, x);
  copy_to(z_buffer, z);
  vkc::BufferView x_view(dev, x_buffer, VK_FORMAT_R32_SFLOAT, "axpby x texels");
  ASSERT_EQ(x_view.texel_count(), n);

  vkc::DescriptorSetLayout set_layout(
      dev,
      {{AXPBY_BINDING_X, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER},
       {AXPBY_BINDING_Z, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
       {AXPBY_BINDING_Y, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}},
      "axpby set layout");
  vkc::PipelineLayout layout(dev, set_layout, sizeof(AxpbyPush), "axpby layout");
  vkc::ShaderModule shader(dev, axpby_spv, "axpby.comp");
  const vkc::SpecConstant constants[] = {
      vkc::SpecConstant::u32(AXPBY_SPEC_WORKGROUP_SIZE, workgroup_size)};
  vkc::ComputePipeline pipeline(dev, layout, shader, constants, "axpby");
  vkc::DescriptorPool pool(dev, 1,
                           {{VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, 1},
                            {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 2}},
                           "axpby pool");
  vkc::DescriptorSet set(dev, pool, set_layout, "axpby set");
  set.write_uniform_texel_buffer(AXPBY_BINDING_X, x_view);
  set.write_storage_buffer(AXPBY_BINDING_Z, z_buffer);
  set.write_storage_buffer(AXPBY_BINDING_Y, y_buffer);

  vkc::CommandBuffer cmd(dev, this->pool(), "axpby commands");
  cmd.begin();
  {
    vkc::ScopedLabel label(cmd, "axpby");
    cmd.bind_pipeline(pipeline);
    cmd.bind_descriptor_set(layout, set);
    cmd.push_constants(layout, push);
    cmd.dispatch(vkc::group_count(n, workgroup_size));
  }
  cmd.buffer_barrier(y_buffer, vkc::kComputeWrite, vkc::kHostRead,
                     "the shader's writes of y before the host reads the mapped buffer");
  run_and_wait(cmd, "axpby");

  std::vector<double> reference(n);
  for (std::size_t i = 0; i < n; ++i) reference[i] = double(push.a) * x[i] + double(push.b) * z[i];
  const std::string repro = "n=" + std::to_string(n) + " workgroup=" + std::to_string(workgroup_size) +
                            " seed=" + std::to_string(seed);
  // Also bounds the relative error by 2e-5 wherever |reference| > 0.1.
  EXPECT_THAT(y_buffer.as<float>(), face::testing::MaxAbsDiffWithin(reference, 2e-6)) << repro;
}

INSTANTIATE_TEST_SUITE_P(AwkwardSizes, AxpbyTest,
                         ::testing::Values(AxpbyCase{1, 64}, AxpbyCase{1000003, 64},
                                           AxpbyCase{1000003, 256}, AxpbyCase{77777, 32}));

// Two reduce_sum.comp pipelines over one layout: partial sums, then one
// workgroup over the partials.
struct Reduction {
  static constexpr std::uint32_t kGroups = 64;
  vkc::DescriptorSetLayout set_layout;
  vkc::PipelineLayout layout;
  vkc::ShaderModule shader;
  vkc::ComputePipeline pipeline;
  vkc::DescriptorPool pool;

  Reduction(const vkc::Device& dev, std::uint32_t workgroup_size)
      : set_layout(dev,
                   {{REDUCE_BINDING_IN, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
                    {REDUCE_BINDING_OUT, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}},
                   "reduce set layout"),
        layout(dev, set_layout, sizeof(ReducePush), "reduce layout"),
        shader(dev, reduce_sum_spv, "reduce_sum.comp"),
        pipeline(dev, layout, shader,
                 std::vector{vkc::SpecConstant::u32(REDUCE_SPEC_WORKGROUP_SIZE, workgroup_size)},
                 "reduce sum"),
        pool(dev, 2, {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 4}}, "reduce pool") {}
};

struct ReduceCase {
  std::uint32_t n;
  std::uint32_t workgroup_size;
  float lo;
};

class ReduceTest : public vkc_test::VulkanTest, public ::testing::WithParamInterface<ReduceCase> {};

TEST_P(ReduceTest, MatchesDoublePrecisionSum) {
  const auto [n, workgroup_size, lo] = GetParam();
  const std::uint32_t seed = 99 + n;
  const std::vector<float> values = random_floats(n, lo, 1.0f, seed);
  vkc::Device& dev = device();
  Reduction r(dev, workgroup_size);
  vkc::Buffer input(dev, n * sizeof(float), vkc::kStorageBuffer, vkc::MemoryKind::kHostVisible, "reduce input");
  vkc::Buffer partial(dev, Reduction::kGroups * sizeof(float), vkc::kStorageBuffer,
                      vkc::MemoryKind::kDeviceLocal, "reduce partial sums");
  vkc::Buffer total(dev, sizeof(float), vkc::kStorageBuffer, vkc::MemoryKind::kHostVisible, "reduce total");
  copy_to(input, values);
  vkc::DescriptorSet pass1(dev, r.pool, r.set_layout, "reduce pass 1");
  pass1.write_storage_buffer(REDUCE_BINDING_IN, input);
  pass1.write_storage_buffer(REDUCE_BINDING_OUT, partial);
  vkc::DescriptorSet pass2(dev, r.pool, r.set_layout, "reduce pass 2");
  pass2.write_storage_buffer(REDUCE_BINDING_IN, partial);
  pass2.write_storage_buffer(REDUCE_BINDING_OUT, total);

  vkc::CommandBuffer cmd(dev, pool(), "reduce commands");
  cmd.begin();
  cmd.bind_pipeline(r.pipeline);
  cmd.bind_descriptor_set(r.layout, pass1);
  cmd.push_constants(r.layout, ReducePush{n});
  cmd.dispatch(Reduction::kGroups);
  cmd.buffer_barrier(partial, vkc::kComputeWrite, vkc::kComputeRead,
                     "pass 1's partial sums before pass 2 reads them");
  cmd.bind_descriptor_set(r.layout, pass2);
  cmd.push_constants(r.layout, ReducePush{Reduction::kGroups});
  cmd.dispatch(1);
  cmd.buffer_barrier(total, vkc::kComputeWrite, vkc::kHostRead,
                     "pass 2's total before the host reads the mapped buffer");
  run_and_wait(cmd, "the sum reduction");

  double reference = 0.0, magnitude = 0.0;
  for (float v : values) {
    reference += v;
    magnitude += std::abs(v);
  }
  const double got = total.as<float>()[0];
  EXPECT_LE(std::abs(got - reference), 1e-5 * magnitude)
      << "n=" << n << " workgroup=" << workgroup_size << " seed=" << seed << " got " << got
      << " expected " << reference;
}

INSTANTIATE_TEST_SUITE_P(AwkwardSizes, ReduceTest,
                         ::testing::Values(ReduceCase{1, 64, 0.0f}, ReduceCase{1000003, 64, 0.0f},
                                           ReduceCase{1000003, 256, -1.0f},
                                           ReduceCase{4099, 128, -1.0f}));

TEST_F(ComputeTest, TimestampsAroundDispatchAreNonNegative) {
  vkc::Device& dev = device();
  Reduction r(dev, 64);
  const std::uint32_t n = 1000003;
  vkc::Buffer input(dev, n * sizeof(float), vkc::kStorageBuffer, vkc::MemoryKind::kHostVisible, "timed input");
  vkc::Buffer partial(dev, Reduction::kGroups * sizeof(float), vkc::kStorageBuffer,
                      vkc::MemoryKind::kHostVisible, "timed partials");
  copy_to(input, std::vector<float>(n, 1.0f));
  vkc::DescriptorSet set(dev, r.pool, r.set_layout, "timed set");
  set.write_storage_buffer(REDUCE_BINDING_IN, input);
  set.write_storage_buffer(REDUCE_BINDING_OUT, partial);
  vkc::TimestampQueryPool timestamps(dev, 2, "timed dispatch");

  vkc::CommandBuffer cmd(dev, pool(), "timed commands");
  cmd.begin();
  cmd.reset_queries(timestamps);
  cmd.write_timestamp(timestamps, 0, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT);
  cmd.bind_pipeline(r.pipeline);
  cmd.bind_descriptor_set(r.layout, set);
  cmd.push_constants(r.layout, ReducePush{n});
  cmd.dispatch(Reduction::kGroups);
  cmd.write_timestamp(timestamps, 1, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT);
  run_and_wait(cmd, "the timed dispatch");

  if (!timestamps.supported()) {
    EXPECT_EQ(timestamps.elapsed_ns(0, 1), std::nullopt);
    GTEST_SKIP() << "device has no compute timestamps";
  }
  const auto ticks = timestamps.read_ticks(0, 2);
  ASSERT_EQ(ticks.size(), 2u);
  EXPECT_LE(ticks[0], ticks[1]);
  const std::optional<double> ns = timestamps.elapsed_ns(0, 1);
  ASSERT_TRUE(ns.has_value());
  EXPECT_GE(*ns, 0.0);
  EXPECT_LT(*ns, 60e9);
  std::cerr << "  reduce pass over " << n << " floats: " << *ns / 1e6 << " ms (period "
            << timestamps.period_ns() << " ns)\n";
}

TEST_F(ComputeTest, UnwrittenTimestampsAreAnErrorNotAHang) {
  vkc::TimestampQueryPool timestamps(device(), 2, "never written");
  if (!timestamps.supported()) GTEST_SKIP() << "device has no compute timestamps";
  vkc::CommandBuffer cmd(device(), pool(), "reset only");
  cmd.begin();
  cmd.reset_queries(timestamps);
  cmd.end();
  vkc::Fence fence(device(), "reset done");
  device().submit(cmd, fence, "the query reset");
  fence.wait("the query reset");
  try {
    (void)timestamps.elapsed_ns(0, 1);
    FAIL() << "read timestamps that were never written";
  } catch (const vkc::Error& e) {
    EXPECT_NE(std::string(e.what()).find("are not available"), std::string::npos) << e.what();
  }
}

TEST_F(ComputeTest, DeviceLocalBufferRoundTripsThroughStaging) {
  vkc::Device& dev = device();
  const std::vector<float> values = random_floats(100003, -5.0f, 5.0f, 7);
  vkc::Buffer buffer(dev, values.size() * sizeof(float), vkc::kStorageBuffer,
                     vkc::MemoryKind::kDeviceLocal, "device-local round trip");
  vkc::upload(dev, pool(), buffer, std::as_bytes(std::span(values)));
  std::vector<float> back(values.size());
  vkc::download(dev, pool(), buffer, std::as_writable_bytes(std::span(back)));
  EXPECT_EQ(back, values);
}

}  // namespace
