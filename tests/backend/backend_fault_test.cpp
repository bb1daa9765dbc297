// Faults injected below the Vulkan backend (vk/testing.h) reach its callers
// as clear vkc::Errors, never a hang or a crash: a device lost while a call
// waits (upload, solve, statistics, reference update) and an allocation that
// fails while the backend is being built. Validation stays silent through
// the unwinding (checked at TearDown), so nothing was freed while in use.
#include "backend_test_fixture.h"
#include "face_scene.h"
#include "synthetic_face.h"
#include "vk/error.h"
#include "vk/testing.h"

#include <functional>
#include <string>

namespace face::testing {
namespace {

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

class FaultTest : public VulkanBackendTest {
 protected:
  FaultTest() : scene_({160, 120}, 7), b0_(scene_.rest(60.0f)), frame_(scene_.grey_at(b0_)) {
    patch_maps_at(scene_.geometry(), scene_.camera(), b0_, (*test_layouts())[SfiKind::kPose], maps_);
  }
  TrainedFace face() { return synthetic_face(3, *test_layouts(), scene_.geometry(), scene_.camera(), b0_, frame_, 1); }
  // A backend with one stream on frame_, ready for passes over the pose SFI.
  std::unique_ptr<VulkanBackend> ready_backend() {
    auto backend = make_backend(test_layouts());
    backend->add_stream(face());
    backend->set_frame(0, frame_);
    return backend;
  }
  // `call` must fail with a lost device, saying so and naming the wait.
  static void expect_device_lost(const std::function<void()>& call, const std::string& what) {
    const vkc::testing::ScopedDeviceLoss lose;
    try {
      call();
      FAIL() << what << " returned although the device was lost";
    } catch (const vkc::Error& e) {
      EXPECT_TRUE(e.is_device_lost()) << what << ": " << e.what();
      EXPECT_EQ(e.result(), VK_ERROR_DEVICE_LOST) << what;
      EXPECT_TRUE(contains(e.what(), "vkWaitForFences failed with VK_ERROR_DEVICE_LOST")) << e.what();
      EXPECT_TRUE(contains(e.what(), "the Vulkan device must be recreated")) << e.what();
    }
    EXPECT_EQ(vkc::testing::pending_device_losses(), 0) << what << " never waited";
  }

  FaceScene scene_;
  State b0_;
  cv::Mat frame_;
  PatchMaps maps_;
  const int stream_ = 0;
  const PatchMaps* one_ = &maps_;
};

TEST_F(FaultTest, ADeviceLostInEveryKindOfCallIsAClearError) {
  const auto backend = ready_backend();
  std::vector<Eigen::VectorXf> deltas(1);
  std::vector<ResidualStats> stats(1);
  expect_device_lost([&] { backend->solve(0, {&stream_, 1}, {&one_, 1}, deltas); }, "solve");
  expect_device_lost([&] { backend->residual_stats(SfiKind::kPose, {&stream_, 1}, {&one_, 1}, stats); },
                     "residual_stats");
  expect_device_lost([&] { backend->update_reference(SfiKind::kPose, {&stream_, 1}, {&one_, 1}, 0.5f); },
                     "update_reference");
  expect_device_lost([&] { backend->reference(0, SfiKind::kPose); }, "reference download");
  expect_device_lost([&] { backend->add_stream(face()); }, "add_stream upload");
}

TEST_F(FaultTest, ADeviceLostWhileBuildingTheBackendIsAClearError) {
  expect_device_lost([&] { make_backend(test_layouts()); }, "construction");
}

TEST_F(FaultTest, ADeviceLostMidSolveNamesWhatWasRunning) {
  const auto backend = ready_backend();
  std::vector<Eigen::VectorXf> deltas(1);
  const vkc::testing::ScopedDeviceLoss lose;
  try {
    backend->solve(0, {&stream_, 1}, {&one_, 1}, deltas);
    FAIL() << "solve returned although the device was lost";
  } catch (const vkc::Error& e) {
    EXPECT_TRUE(contains(e.what(), "waiting on fence 'face backend call done'")) << e.what();
    EXPECT_TRUE(contains(e.what(), "injected")) << "says it was a test: " << e.what();
  }
}

TEST_F(FaultTest, AnAllocationFailingWhileBuildingTheBackendIsAClearError) {
  for (int failures : {1, 2, 5}) {
    const vkc::testing::ScopedAllocationFailures fail(failures);
    try {
      make_backend(test_layouts());
      FAIL() << "a backend built while " << failures << " allocations fail";
    } catch (const vkc::Error& e) {
      EXPECT_TRUE(e.is_out_of_memory()) << e.what();
      EXPECT_TRUE(contains(e.what(), "bytes of")) << "says how much: " << e.what();
    }
  }
  // Nothing stays broken: the next backend works.
  const auto backend = ready_backend();
  std::vector<Eigen::VectorXf> deltas(1);
  backend->solve(0, {&stream_, 1}, {&one_, 1}, deltas);
  EXPECT_TRUE(deltas[0].allFinite());
}

}  // namespace
}  // namespace face::testing
