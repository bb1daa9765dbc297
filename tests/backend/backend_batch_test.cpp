// The whole-frame path on the device (one submit per batch: step.comp poses
// the mesh and writes the patch maps, the passes of eq. 10 and 11 follow)
// against the same batches on the CPU backend, which builds its patch maps
// on the host: the same statistics at the start with no iteration (so the
// device's meshes and maps are the host's), the same states and committed
// references after iterations, one vkQueueSubmit per batch, frames decoded
// in place, and misuse as clear errors.
#include "backend/cpu_backend.h"
#include "backend_test_fixture.h"
#include "face_scene.h"
#include "synthetic_face.h"
#include "matchers.h"
#include "region_stats_match.h"

#include <cmath>
#include <stdexcept>

namespace face::testing {
namespace {

constexpr int kVariant = 3;

// Streams on one rendered face at different poses, each with a model of
// random G (no training), some turned far enough that triangles face away
// and some partly outside the frame.
struct Streams {
  std::shared_ptr<const SfiLayouts> layouts = test_layouts();
  FaceScene scene{{200, 160}, 7};
  cv::Mat frame;
  std::vector<State> starts;
  std::vector<TrainedFace> faces;

  explicit Streams(int count) {
    const State rest = scene.rest(90.0f);
    frame = scene.grey_at(rest);
    for (int s = 0; s < count; ++s) {
      State b = rest;
      b[kRy] = -45.0f + 90.0f * static_cast<float>(s) / static_cast<float>(std::max(count - 1, 1));
      b[kRx] = s % 2 ? 8.0f : -6.0f;
      b[kRz] = 4.0f * static_cast<float>(s % 3) - 4.0f;
      b[kTx] += s % 4 == 3 ? 0.9f : 0.05f * static_cast<float>(s);  // the last of four half outside
      b[kJawDrop] = 0.1f * static_cast<float>(s % 3);
      b[kEyesClosed] = 0.2f;
      starts.push_back(b);
      // Small G: a few iterations move b a little, never far.
      faces.push_back(synthetic_face(kVariant, *layouts, scene.geometry(), scene.camera(), b, frame,
                                     static_cast<std::uint32_t>(11 + s)));
      for (LinearStage& stage : faces.back().stages) stage.regression.G *= 0.02f;
    }
  }

  void add_to(TrackingBackend& backend) const {
    for (std::size_t s = 0; s < faces.size(); ++s) {
      ASSERT_EQ(backend.add_stream(faces[s], scene.geometry(), scene.camera(), frame.size()), static_cast<int>(s));
      backend.set_frame(static_cast<int>(s), frame);
    }
  }
  // Stream s's face moved k hundredths of a model unit sideways.
  cv::Mat moved(int s, int k) const { return scene.grey_at(starts[s] + State::Unit(kTx) * 0.01f * static_cast<float>(k)); }
  std::vector<FrameRequest> requests(bool commit) const {
    std::vector<FrameRequest> out;
    for (std::size_t s = 0; s < starts.size(); ++s) out.push_back({static_cast<int>(s), starts[s], commit});
    return out;
  }
};

std::vector<FrameResult> run(TrackingBackend& backend, std::span<const FrameRequest> batch,
                             const BatchSettings& settings) {
  backend.submit(batch, settings);
  const std::span<const FrameResult> out = backend.collect();
  return {out.begin(), out.end()};
}

class BatchTest : public VulkanBackendTest {
 protected:
  // A backend under test and a reference one (another Vulkan backend, or
  // the CPU backend), both holding `streams`.
  std::pair<std::unique_ptr<VulkanBackend>, std::unique_ptr<TrackingBackend>> two_backends(const Streams& streams,
                                                                                         bool cpu_reference = false) const {
    auto gpu = make_backend(streams.layouts);
    std::unique_ptr<TrackingBackend> reference;
    if (cpu_reference) reference = std::make_unique<CpuBackend>(streams.layouts);
    else reference = make_backend(streams.layouts);
    streams.add_to(*gpu);
    streams.add_to(*reference);
    return {std::move(gpu), std::move(reference)};
  }
};

TEST_F(BatchTest, WithoutIterationsTheDevicePosesTheMeshAsTheHostDoes) {
  const Streams streams(8);
  const auto [gpu, cpu] = two_backends(streams, /*cpu_reference=*/true);
  const auto batch = streams.requests(false);
  const std::vector<FrameResult> want = run(*cpu, batch, {0, 1.0f});
  const std::vector<FrameResult> got = run(*gpu, batch, {0, 1.0f});
  int judged = 0;
  for (std::size_t s = 0; s < batch.size(); ++s) {
    EXPECT_EQ(got[s].state, batch[s].start) << "stream " << s << ": no iteration, no change";
    // Maps within ~1e-5 px of the host's: a pixel on the frame's edge may flip.
    EXPECT_NEAR(got[s].stats.valid, want[s].stats.valid, 2) << "stream " << s;
    EXPECT_GT(want[s].stats.valid, 1000) << "stream " << s << " has a face to sample";
    EXPECT_NEAR(got[s].stats.residual_sq, want[s].stats.residual_sq, 2e-3 * want[s].stats.residual_sq + 1e-3)
        << "stream " << s;
    EXPECT_NEAR(got[s].stats.reference_sum, want[s].stats.reference_sum, 2e-3 * want[s].stats.reference_sum)
        << "stream " << s;
    judged += testing::expect_regions_match(got[s].stats, want[s].stats, 2, 2e-3, 1e-3, "stream " + std::to_string(s));
  }
  EXPECT_GE(2 * judged, kSfiRegions * static_cast<int>(batch.size())) << "most regions have a correlation to compare";
}

TEST_F(BatchTest, IterationsAndCommittedReferencesFollowTheCpu) {
  const Streams streams(5);
  const auto [gpu, cpu] = two_backends(streams, /*cpu_reference=*/true);
  const BatchSettings settings{3, 0.8f, 0.7f, 0.4f};  // damped steps
  for (int frame = 0; frame < 3; ++frame) {
    // Stream s commits its previous frame's update on odd s only.
    std::vector<FrameRequest> batch = streams.requests(false);
    for (FrameRequest& r : batch) r.commit_reference = r.stream % 2 == 1;
    const std::vector<FrameResult> want = run(*cpu, batch, settings);
    const std::vector<FrameResult> got = run(*gpu, batch, settings);
    for (std::size_t s = 0; s < batch.size(); ++s) {
      ASSERT_TRUE(want[s].state.allFinite());
      EXPECT_NE(want[s].state, batch[s].start) << "the iterations moved b";
      const float scale = 1.0f + want[s].state.cwiseAbs().maxCoeff();
      EXPECT_THAT(got[s].state, testing::MaxAbsDiffWithin(want[s].state, 1e-4f * scale))
          << "frame " << frame << ", stream " << s;
      EXPECT_NEAR(got[s].stats.residual_sq, want[s].stats.residual_sq, 2e-3 * want[s].stats.residual_sq + 1e-3);
    }
  }
  for (int s = 0; s < static_cast<int>(streams.faces.size()); ++s) {
    for (SfiKind sfi : {SfiKind::kPose, SfiKind::kUpperFace, SfiKind::kLowerFace}) {
      const std::vector<float> want = cpu->reference(s, sfi), got = gpu->reference(s, sfi);
      const std::vector<float>& trained = streams.faces[s].reference[static_cast<int>(sfi)];
      ASSERT_EQ(got.size(), want.size());
      float worst = 0, moved = 0;
      for (std::size_t i = 0; i < want.size(); ++i) {
        worst = std::max(worst, std::abs(got[i] - want[i]));
        moved = std::max(moved, std::abs(want[i] - trained[i]));
      }
      EXPECT_LE(worst, 1e-4f) << "stream " << s << ", SFI " << static_cast<int>(sfi);
      if (s % 2 == 1) {
        EXPECT_GT(moved, 1e-3f) << "committed updates changed stream " << s << "'s reference";
      } else {
        EXPECT_EQ(moved, 0.0f) << "stream " << s << " never committed";
      }
    }
  }
}

// The eyes-and-brows stage with a step of its own (BatchSettings::eyes_step),
// and the batch recorded again whenever the settings change.
TEST_F(BatchTest, TheEyesOwnStepFollowsTheCpu) {
  const Streams streams(3);
  const auto [gpu, cpu] = two_backends(streams, /*cpu_reference=*/true);
  const BatchSettings damped{3, 1.0f, 0.7f, 0.4f}, eyes_own{3, 1.0f, 0.7f, 0.4f, 1.0f};
  const std::vector<FrameRequest> batch = streams.requests(false);
  std::vector<FrameResult> damped_want;
  for (const BatchSettings* settings : {&eyes_own, &damped, &eyes_own}) {
    const std::vector<FrameResult> want = run(*cpu, batch, *settings);
    const std::vector<FrameResult> got = run(*gpu, batch, *settings);
    if (settings == &damped) damped_want = want;
    for (std::size_t s = 0; s < batch.size(); ++s) {
      ASSERT_TRUE(want[s].state.allFinite());
      const float scale = 1.0f + want[s].state.cwiseAbs().maxCoeff();
      EXPECT_THAT(got[s].state, testing::MaxAbsDiffWithin(want[s].state, 1e-4f * scale))
          << "eyes step " << settings->eyes_step << ", stream " << s;
    }
  }
  // Only the eyes' stage steps otherwise: the pose (its stage runs first) is the same, the lids are not.
  const std::vector<FrameResult> own = run(*cpu, batch, eyes_own);
  bool differs = false;
  for (std::size_t s = 0; s < batch.size(); ++s) {
    EXPECT_EQ(own[s].state.head<kPoseSize>(), damped_want[s].state.head<kPoseSize>())
        << "the pose stage's steps are its own";
    differs = differs || own[s].state[kEyesClosed] != damped_want[s].state[kEyesClosed];
  }
  EXPECT_TRUE(differs) << "the eyes' stage took other steps";
}

TEST_F(BatchTest, ABatchIsOneSubmit) {
  const Streams streams(3);
  const auto gpu = make_backend(streams.layouts);
  streams.add_to(*gpu);
  run(*gpu, streams.requests(false), {5, 0.99f});  // records the command buffer
  const std::uint64_t before = gpu->submit_count();
  for (int frame = 0; frame < 4; ++frame) run(*gpu, streams.requests(true), {5, 0.99f});
  EXPECT_EQ(gpu->submit_count() - before, 4u);
}

TEST_F(BatchTest, FramesDecodedIntoTheFrameBufferAreTrackedInPlace) {
  const Streams streams(2);
  const auto copied = make_backend(streams.layouts);
  const auto in_place = make_backend(streams.layouts);
  streams.add_to(*copied);
  streams.add_to(*in_place);
  const cv::Size size = streams.frame.size();
  const void* previous = nullptr;
  for (int frame = 0; frame < 3; ++frame) {
    const cv::Mat shifted = streams.scene.grey_at(streams.starts[0] + State::Unit(kTx) * 0.01f * float(frame));
    for (int s = 0; s < 2; ++s) {
      cv::Mat buffer = in_place->frame_buffer(s, size);
      ASSERT_EQ(buffer.size(), size);
      if (s == 0) {
        EXPECT_NE(buffer.data, previous) << "two buffers per stream take turns";
        previous = buffer.data;
      }
      shifted.copyTo(buffer);  // a decoder writing into it
      EXPECT_EQ(buffer.data, in_place->frame_buffer(s, size).data) << "until the next submit, the same buffer";
      in_place->set_frame(s, buffer);
      copied->set_frame(s, shifted);
    }
    const auto batch = streams.requests(true);
    const std::vector<FrameResult> a = run(*copied, batch, {2, 0.9f});
    const std::vector<FrameResult> b = run(*in_place, batch, {2, 0.9f});
    for (int s = 0; s < 2; ++s) {
      EXPECT_EQ(a[s].state, b[s].state) << "frame " << frame;
      EXPECT_EQ(a[s].stats.residual_sq, b[s].stats.residual_sq);
    }
  }
}

TEST_F(BatchTest, AStreamSittingOutKeepsItsFrameAndItsBufferTurn) {
  // Stream 1 is listed in batches 0, 3 and 4 only, its next frame decoded in
  // place while a batch runs and held while it sits out; stream 0, in every
  // batch, keeps tracking the frame it has.
  const Streams streams(2);
  const auto [gpu, reference] = two_backends(streams);
  const cv::Size size = streams.frame.size();
  auto frame_at = [&](int k) { return streams.moved(1, k); };
  const std::vector<bool> with_1 = {true, false, false, true, true};
  int frame = 0;
  const void* current = nullptr;
  cv::Mat ahead = gpu->frame_buffer(1, size);
  frame_at(frame).copyTo(ahead);
  for (std::size_t k = 0; k < with_1.size(); ++k) {
    std::vector<FrameRequest> batch = {{0, streams.starts[0], true}};
    if (with_1[k]) {
      batch.push_back({1, streams.starts[1], true});
      gpu->set_frame(1, ahead);
      reference->set_frame(1, frame_at(frame++));
      current = ahead.data;
      ahead.release();
    }
    gpu->submit(batch, {2, 0.9f});
    if (ahead.empty()) {
      ahead = gpu->frame_buffer(1, size);
      EXPECT_NE(static_cast<const void*>(ahead.data), current) << "batch " << k << ": the frame it reads is not handed out";
      frame_at(frame).copyTo(ahead);
    }
    const std::span<const FrameResult> got = gpu->collect();
    const std::vector<FrameResult> want = run(*reference, batch, {2, 0.9f});
    ASSERT_EQ(got.size(), want.size());
    for (std::size_t i = 0; i < got.size(); ++i) EXPECT_EQ(got[i].state, want[i].state) << "batch " << k;
  }
}

TEST_F(BatchTest, FramesGrowingWhileABatchRunsLeaveItsFramesAndHandedOutBuffers) {
  // The frame store grows (another stream takes a larger frame size) while
  // a batch runs on it and after the next frames were decoded into it; the
  // batch, the next one, and one that reuses the current frames agree with
  // a backend whose store never grew. The validation layer would report the
  // running batch's buffer being destroyed.
  const Streams streams(3);
  const auto [gpu, reference] = two_backends(streams);
  const cv::Size size = streams.frame.size();
  auto frame_at = [&](int k) { return streams.moved(0, k); };
  const std::vector<FrameRequest> batch = {{0, streams.starts[0], true}, {1, streams.starts[1], true}};
  auto check = [&](std::span<const FrameResult> got, const char* what) {
    const std::vector<FrameResult> want = run(*reference, batch, {2, 0.9f});
    ASSERT_EQ(got.size(), want.size());
    for (std::size_t i = 0; i < got.size(); ++i) {
      EXPECT_EQ(got[i].state, want[i].state) << what << ", stream " << i;
      EXPECT_EQ(got[i].stats.residual_sq, want[i].stats.residual_sq) << what << ", stream " << i;
    }
  };
  std::vector<cv::Mat> next(2);
  for (int s = 0; s < 2; ++s) {
    cv::Mat buffer = gpu->frame_buffer(s, size);
    frame_at(1).copyTo(buffer);
    gpu->set_frame(s, buffer);
    reference->set_frame(s, frame_at(1));
  }
  gpu->submit(batch, {2, 0.9f});
  for (int s = 0; s < 2; ++s) {
    next[s] = gpu->frame_buffer(s, size);
    frame_at(2).copyTo(next[s]);
  }
  for (int grow = 1; grow <= 3; ++grow) gpu->frame_buffer(2, {size.width * 2 * grow, size.height * 2 * grow});
  check(gpu->collect(), "the batch that ran while the store grew");
  for (int s = 0; s < 2; ++s) {
    gpu->set_frame(s, next[s]);  // decoded before the store grew
    reference->set_frame(s, frame_at(2));
  }
  check(run(*gpu, batch, {2, 0.9f}), "frames decoded into buffers handed out before it grew");
  gpu->frame_buffer(2, {size.width * 9, size.height * 9});
  check(run(*gpu, batch, {2, 0.9f}), "the current frames, carried into the grown store");
}

TEST_F(BatchTest, MisuseIsAClearError) {
  const Streams streams(2);
  const auto gpu = make_backend(streams.layouts);
  streams.add_to(*gpu);
  EXPECT_THROW(gpu->collect(), std::logic_error);
  auto batch = streams.requests(false);
  gpu->submit(batch, {1, 0.9f});
  EXPECT_THROW(gpu->submit(batch, {1, 0.9f}), std::logic_error);
  EXPECT_THROW(gpu->replace_stream(0, streams.faces[0]), std::logic_error);
  EXPECT_EQ(gpu->collect().size(), 2u);
  batch[1].stream = 0;
  EXPECT_THROW(gpu->submit(batch, {1, 0.9f}), std::invalid_argument);
  batch[1].stream = 7;
  EXPECT_THROW(gpu->submit(batch, {1, 0.9f}), std::out_of_range);
}

}  // namespace
}  // namespace face::testing
