// The CPU backend's whole-frame path (submit/collect) against the same
// frame spelled out with the single passes and host patch maps, which is
// how the tracker ran before batches: every iteration of every stage, the
// clamps, the SFI_1 statistics at the final state, and the reference update
// applied only where the next batch commits it. Bit for bit, on one thread
// and on several; and the frame buffers that take turns.
#include "backend/cpu_backend.h"
#include "synthetic_face.h"
#include "test_data.h"
#include "train/state_limits.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace face {
namespace {

constexpr int kStreams = 6;

struct Scene {
  std::shared_ptr<const SfiLayouts> layouts = SfiLayouts::build(testing::candide());
  FaceGeometry geometry{testing::candide(), {}};
  Camera camera = Camera::default_for(160, 120);
  std::vector<cv::Mat> frames;
  std::vector<State> starts;
  std::vector<TrainedFace> faces;

  explicit Scene(int variant) {
    for (int s = 0; s < kStreams; ++s) {
      cv::Mat frame(120, 160, CV_8UC1);
      cv::RNG(static_cast<std::uint64_t>(s + 3)).fill(frame, cv::RNG::UNIFORM, 0, 256);
      cv::GaussianBlur(frame, frame, {0, 0}, 2.0);
      frames.push_back(frame);
      State b = State::Zero();
      b[kTz] = 2.0f;
      b[kRy] = -20.0f + 8.0f * static_cast<float>(s);
      b[kTx] = 0.05f * static_cast<float>(s - 2);
      b[kJawDrop] = 1.3f;  // past its clamp: the first update brings it back
      starts.push_back(b);
      faces.push_back(testing::synthetic_face(variant, *layouts, geometry, camera, b, frame,
                                              static_cast<std::uint32_t>(s)));
      for (LinearStage& stage : faces.back().stages) {
        stage.regression.G *= 0.05f;
        stage.refinement.G *= 0.05f;
      }
    }
  }
};

// One frame of stream s with the single passes: what submit() must equal.
FrameResult by_single_passes(CpuBackend& backend, const Scene& scene, int s, const State& start,
                             const BatchSettings& settings, const TrainedFace& face) {
  const std::vector<int> one = {s};
  State b = start;
  PatchMaps maps;
  for (std::size_t k = 0; k < face.stages.size(); ++k) {
    const LinearStage& stage = face.stages[k];
    for (int it = 0; it < settings.iterations; ++it) {
      patch_maps_at(scene.geometry, scene.camera, b, (*scene.layouts)[stage.sfi], maps);
      const PatchMaps* pointer = &maps;
      std::vector<Eigen::VectorXf> delta(1);
      backend.solve(StageModel(static_cast<int>(k), stage.has_refinement() && it >= settings.refine_from), one,
                    {&pointer, 1}, delta);
      // The eyes-and-brows stage takes its own step where one is set.
      const bool own = stage.sfi == SfiKind::kUpperFace && settings.eyes_step > 0.0f;
      const float step = own ? settings.eyes_step : it == 0 ? settings.first_step : settings.step;
      for (std::size_t p = 0; p < stage.params.size(); ++p)
        b[stage.params[p]] -= step * delta[0][static_cast<Eigen::Index>(p)];
      b = clamp_animation(b);
    }
  }
  FrameResult out;
  out.state = b;
  patch_maps_at(scene.geometry, scene.camera, b, (*scene.layouts)[SfiKind::kPose], maps);
  const PatchMaps* pointer = &maps;
  backend.residual_stats(SfiKind::kPose, one, {&pointer, 1}, {&out.stats, 1});
  return out;
}

class WholeFrame : public ::testing::TestWithParam<std::tuple<int, int>> {};

TEST_P(WholeFrame, EqualsTheSinglePassesBitForBit) {
  const auto [variant, threads] = GetParam();
  const Scene scene(variant);
  CpuBackendOptions options;
  options.threads = threads;
  CpuBackend batched(scene.layouts, options), single(scene.layouts, options);
  for (int s = 0; s < kStreams; ++s) {
    batched.add_stream(scene.faces[s], scene.geometry, scene.camera, scene.frames[s].size());
    single.add_stream(scene.faces[s]);
    batched.set_frame(s, scene.frames[s]);
    single.set_frame(s, scene.frames[s]);
  }
  const BatchSettings settings{3, 0.8f, 0.7f, 0.4f, 0.9f};  // the eyes' stage its own step
  std::vector<State> finals(kStreams);
  bool clamped = false;
  for (int frame = 0; frame < 3; ++frame) {
    std::vector<FrameRequest> batch;
    for (int s = 0; s < kStreams; ++s) batch.push_back({s, scene.starts[s], s % 3 != 0});
    // The single passes apply eq. 11 for the frames the batch commits: the previous one's.
    if (frame > 0) {
      for (int s = 0; s < kStreams; ++s) {
        if (s % 3 == 0) continue;
        for (const LinearStage& stage : scene.faces[s].stages) {
          PatchMaps maps;
          patch_maps_at(scene.geometry, scene.camera, finals[s], (*scene.layouts)[stage.sfi], maps);
          const PatchMaps* pointer = &maps;
          const std::vector<int> one = {s};
          single.update_reference(stage.sfi, one, {&pointer, 1}, settings.alpha);
        }
      }
    }
    batched.submit(batch, settings);
    const std::span<const FrameResult> got = batched.collect();
    ASSERT_EQ(got.size(), batch.size());
    for (int s = 0; s < kStreams; ++s) {
      const FrameResult want = by_single_passes(single, scene, s, scene.starts[s], settings, scene.faces[s]);
      EXPECT_EQ(got[s].state, want.state) << "frame " << frame << ", stream " << s;
      EXPECT_EQ(got[s].stats.valid, want.stats.valid);
      EXPECT_EQ(got[s].stats.residual_sq, want.stats.residual_sq);
      EXPECT_NE(got[s].state, scene.starts[s]);
      clamped = clamped || got[s].state[kJawDrop] == kAnimationRange[kJawDrop - kPoseSize].hi;
      finals[s] = got[s].state;
    }
  }
  EXPECT_TRUE(clamped) << "some stream's jaw drop reached its clamp";
  for (int s = 0; s < kStreams; ++s)
    for (SfiKind sfi : {SfiKind::kPose, SfiKind::kUpperFace, SfiKind::kLowerFace})
      EXPECT_EQ(batched.reference(s, sfi), single.reference(s, sfi)) << "stream " << s;
}

INSTANTIATE_TEST_SUITE_P(VariantsAndThreads, WholeFrame,
                         ::testing::Values(std::tuple{1, 1}, std::tuple{2, 1}, std::tuple{3, 1}, std::tuple{3, 3}));

TEST(WholeFrameBuffers, TwoBuffersPerStreamTakeTurns) {
  const Scene scene(3);
  CpuBackend backend(scene.layouts);
  backend.add_stream(scene.faces[0], scene.geometry, scene.camera, scene.frames[0].size());
  const cv::Size size(160, 120);
  const cv::Mat first = backend.frame_buffer(0, size);
  EXPECT_EQ(first.data, backend.frame_buffer(0, size).data) << "the same buffer until the next submit";
  scene.frames[0].copyTo(first);
  backend.set_frame(0, first);
  const std::vector<FrameRequest> batch = {{0, scene.starts[0], false}};
  backend.submit(batch, {1, 0.9f});
  const cv::Mat second = backend.frame_buffer(0, size);
  EXPECT_NE(second.data, first.data) << "the submitted frame stays untouched while the next is decoded";
  backend.collect();
  backend.submit(batch, {1, 0.9f});  // the same frame again
  EXPECT_EQ(backend.frame_buffer(0, size).data, second.data) << "the first buffer still holds the stream's frame";
  backend.collect();
  scene.frames[0].copyTo(second);
  backend.set_frame(0, second);
  EXPECT_EQ(backend.frame_buffer(0, size).data, first.data) << "the turns follow the frame set, not the batches";
  EXPECT_THROW(backend.frame_buffer(0, {100, 80}), std::invalid_argument);
  EXPECT_THROW(backend.collect(), std::logic_error);
}

TEST(WholeFrameBuffers, AStreamWithoutGeometryIsAClearError) {
  const Scene scene(3);
  CpuBackend backend(scene.layouts);
  backend.add_stream(scene.faces[0]);
  backend.set_frame(0, scene.frames[0]);
  const std::vector<FrameRequest> batch = {{0, scene.starts[0], false}};
  EXPECT_THROW(backend.submit(batch, {1, 0.9f}), std::logic_error);
}

}  // namespace
}  // namespace face
