// The Vulkan backend's device, options and failure paths: it runs on
// lavapipe with validation on (what CI relies on), and a missing device,
// running out of memory or a wait that runs out are clear errors.
#include "backend/cpu_backend.h"
#include "backend_test_fixture.h"
#include "face_scene.h"
#include "scoped_env.h"
#include "synthetic_face.h"
#include "vk/error.h"
#include "vk/testing.h"
#include "matchers.h"

#include <cstdlib>
#include <optional>
#include <string>

namespace face::testing {
namespace {


bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// What make_vulkan_backend throws with `o`; nothing when it succeeds.
std::optional<vkc::Error> creation_error(const VulkanBackendOptions& o) {
  try {
    make_vulkan_backend(test_layouts(), o);
  } catch (const vkc::Error& e) {
    return e;
  }
  return std::nullopt;
}

using DeviceTest = VulkanBackendTest;

TEST_F(DeviceTest, RunsOnLavapipeWithValidation) {
  const auto backend = make_backend(test_layouts());
  const vkc::DeviceInfo& device = backend->device();
  EXPECT_EQ(device.type, VK_PHYSICAL_DEVICE_TYPE_CPU) << device.describe();
  EXPECT_TRUE(contains(device.name, "llvmpipe") || device.driver_name == "llvmpipe") << device.describe();
  EXPECT_TRUE(backend->validation_enabled());
  EXPECT_EQ(vulkan_device_of(*backend), &device);
  bool logged = false;
  for (const std::string& line : log_lines()) logged = logged || contains(line, "chosen by");
  EXPECT_TRUE(logged) << "the device choice is logged";
}

TEST_F(DeviceTest, TheCpuBackendHasNoVulkanDevice) {
  const CpuBackend cpu(test_layouts());
  EXPECT_EQ(vulkan_device_of(cpu), nullptr);
}

TEST_F(DeviceTest, NoDeviceIsAClearError) {
  const ScopedEnv icd("VK_ICD_FILENAMES", "/nonexistent/cca_no_icd.json");
  const ScopedEnv driver("VK_DRIVER_FILES", "/nonexistent/cca_no_icd.json");
  VulkanBackendOptions o;  // no validation layer: it would complain about the missing driver
  o.log = [](std::string_view) {};
  const std::optional<vkc::Error> e = creation_error(o);
  ASSERT_TRUE(e) << "a backend without any Vulkan driver";
  EXPECT_EQ(e->kind(), vkc::ErrorKind::kNotFound) << e->what();
  EXPECT_TRUE(contains(e->what(), "no Vulkan device found")) << e->what();
}

TEST_F(DeviceTest, AnUnknownDeviceIsAClearError) {
  VulkanBackendOptions o = options();
  o.device = "no-such-gpu";
  const std::optional<vkc::Error> e = creation_error(o);
  ASSERT_TRUE(e) << "a backend on a device that does not exist";
  EXPECT_EQ(e->kind(), vkc::ErrorKind::kNotFound) << e->what();
  EXPECT_TRUE(contains(e->what(), "no-such-gpu")) << e->what();
  EXPECT_TRUE(contains(e->what(), "llvmpipe")) << "lists what is available: " << e->what();
}

TEST_F(DeviceTest, OptionsRejectNonsense) {
  VulkanBackendOptions o;
  o.workgroup_size = 48;
  EXPECT_THROW(o.Check(), std::invalid_argument);
  o.workgroup_size = 2048;
  EXPECT_THROW(o.Check(), std::invalid_argument);
  o.workgroup_size = 64;
  o.fence_timeout = std::chrono::nanoseconds(0);
  EXPECT_THROW(o.Check(), std::invalid_argument);
}

class FailureTest : public VulkanBackendTest {
 protected:
  FailureTest() : scene_({160, 120}, 5), b0_(scene_.rest(60.0f)), frame_(scene_.grey_at(b0_)) {}
  TrainedFace face() { return synthetic_face(3, *test_layouts(), scene_.geometry(), scene_.camera(), b0_, frame_, 1); }
  FaceScene scene_;
  State b0_;
  cv::Mat frame_;
};

// After the tracker retrains a stream, the device must use its new G and x_ref
// (and the other streams keep theirs): compared with a CPU backend given the
// same faces.
TEST_F(FailureTest, AReplacedStreamUsesItsNewModel) {
  const auto backend = make_backend(test_layouts());
  CpuBackend cpu(test_layouts());
  const TrainedFace first = face();
  cv::Mat dimmer;
  frame_.convertTo(dimmer, -1, 0.7);  // new light: another x_ref, another G
  const TrainedFace retrained =
      synthetic_face(3, *test_layouts(), scene_.geometry(), scene_.camera(), b0_, dimmer, 2);
  ASSERT_NE(retrained.reference[0], first.reference[0]);
  for (int s = 0; s < 2; ++s) {
    ASSERT_EQ(backend->add_stream(first), s);
    cpu.add_stream(first);
    backend->set_frame(s, frame_);
    cpu.set_frame(s, frame_);
  }
  backend->replace_stream(1, retrained);
  cpu.replace_stream(1, retrained);
  EXPECT_EQ(backend->reference(1, SfiKind::kPose), retrained.reference[0]);
  EXPECT_EQ(backend->reference(0, SfiKind::kPose), first.reference[0]);

  State moved = b0_;
  moved[kRy] += 3.0f;
  PatchMaps maps;
  patch_maps_at(scene_.geometry(), scene_.camera(), moved, (*test_layouts())[SfiKind::kPose], maps);
  const std::vector<int> streams{0, 1};
  const std::vector<const PatchMaps*> both{&maps, &maps};
  std::vector<Eigen::VectorXf> on_device(2), on_cpu(2);
  backend->solve(0, streams, both, on_device);
  cpu.solve(0, streams, both, on_cpu);
  for (int s = 0; s < 2; ++s)
    EXPECT_THAT(on_device[s], testing::MaxAbsDiffWithin(on_cpu[s], 1e-4)) << "stream " << s;
  EXPECT_GT((on_cpu[0] - on_cpu[1]).cwiseAbs().maxCoeff(), 1e-3) << "the two models must differ for this to test anything";
  EXPECT_THROW(backend->replace_stream(2, retrained), std::out_of_range);
}

TEST_F(FailureTest, OutOfDeviceMemoryIsAClearErrorAndTheBackendStaysUsable) {
  const auto backend = make_backend(test_layouts());
  const TrainedFace trained = face();
  {
    const vkc::testing::ScopedAllocationFailures fail(1);
    try {
      backend->add_stream(trained);
      FAIL() << "an allocation that fails";
    } catch (const vkc::Error& e) {
      EXPECT_TRUE(e.is_out_of_memory()) << e.what();
      EXPECT_TRUE(contains(e.what(), "bytes")) << "says how much: " << e.what();
    }
  }
  EXPECT_EQ(backend->add_stream(trained), 0);
  EXPECT_EQ(backend->reference(0, SfiKind::kPose), trained.reference[0]);
}

TEST_F(FailureTest, AWaitThatRunsOutIsAnErrorNotAHang) {
  VulkanBackendOptions o = options();
  o.fence_timeout = std::chrono::nanoseconds(1000);
  const TrainedFace trained = face();
  PatchMaps maps;
  patch_maps_at(scene_.geometry(), scene_.camera(), b0_, (*test_layouts())[SfiKind::kPose], maps);
  try {
    // Construction and add_stream upload and wait too: whichever wait comes first must fail.
    const auto backend = make_backend(test_layouts(), o);
    std::vector<int> streams;
    for (int s = 0; s < 64; ++s) {
      streams.push_back(backend->add_stream(trained));
      backend->set_frame(s, frame_);
    }
    const std::vector<const PatchMaps*> all(streams.size(), &maps);
    std::vector<Eigen::VectorXf> deltas(streams.size());
    backend->solve(0, streams, all, deltas);
    FAIL() << "64 streams uploaded and solved within microseconds";
  } catch (const vkc::Error& e) {
    EXPECT_EQ(e.kind(), vkc::ErrorKind::kTimeout) << e.what();
    EXPECT_TRUE(contains(e.what(), "device may be lost")) << e.what();
  }
}  // Nothing was freed under the late work: validation would say so at TearDown.

TEST_F(FailureTest, ProfilesEveryShaderItRuns) {
  VulkanBackendOptions o = options();
  o.profile = true;
  o.blocks_per_stream = 3;  // partial sums, then the reduce pass
  const auto backend = make_backend(test_layouts(), o);
  backend->add_stream(face());
  backend->set_frame(0, frame_);
  PatchMaps maps;
  patch_maps_at(scene_.geometry(), scene_.camera(), b0_, (*test_layouts())[SfiKind::kPose], maps);
  const int stream = 0;
  const PatchMaps* one = &maps;
  std::vector<Eigen::VectorXf> deltas(1);
  backend->solve(0, {&stream, 1}, {&one, 1}, deltas);
  backend->end_profile_frame();
  const auto times = backend->profile().shaders;
  ASSERT_EQ(times.size(), 2u);
  EXPECT_EQ(times[0].shader, "solve.comp");
  EXPECT_EQ(times[1].shader, "reduce.comp");
  for (const auto& t : times) {
    EXPECT_EQ(t.dispatches, 1u) << t.shader;
    EXPECT_EQ(t.stage, 0) << t.shader;
    EXPECT_GT(t.total_ms, 0.0) << t.shader;
  }
}

}  // namespace
}  // namespace face::testing
