// Whole synthetic sequences tracked on the Vulkan backend agree with the CPU
// track: every vertex within 0.1% of the face's width on every frame, for
// one stream (Tracker) and for several streams of different frame sizes
// advanced together (MultiTracker).
#include "backend/cpu_backend.h"
#include "backend_test_fixture.h"
#include "face_scene.h"
#include "track/tracker.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>

namespace face::testing {
namespace {

constexpr double kMaxVertexError = 1e-3;  // of the face width, on every frame
constexpr int kFrames = 45;

// A smooth head motion with brow activity and a half blink, around `rest`.
// Gentler than tracker_test's on purpose, and without its jaw drop: there,
// with full steps (the defaults until 22 Dec), the CPU tracker itself turns
// a 1e-7 relative change of Δb into vertex differences of several percent of
// the face width within 40 frames; here the same perturbation stays around
// 1e-6. LargeYawAndAnOpeningJawFollowTheCpuTrack below takes such motion,
// with today's damped defaults.
State trajectory(const State& rest, int frame, float phase) { return gentle_motion(rest, frame, phase, /*lively=*/true); }

using TrackingTest = VulkanBackendTest;

TEST_F(TrackingTest, OneStreamFollowsTheCpuTrack) {
  FaceScene scene({360, 288}, 3);
  const State rest = scene.rest(120.0f);
  const cv::Mat first = scene.grey_at(trajectory(rest, 0, 0.0f));
  const auto layouts = test_layouts();
  Tracker cpu(scene.geometry(), scene.camera(), trajectory(rest, 0, 0.0f), first, {}, layouts);
  Tracker vulkan(scene.geometry(), scene.camera(), trajectory(rest, 0, 0.0f), first, {}, layouts,
                 make_backend(layouts));
  double worst = 0, worst_truth = 0;
  for (int f = 1; f < kFrames; ++f) {
    const cv::Mat frame = scene.grey_at(trajectory(rest, f, 0.0f));
    const TrackedFrame want = cpu.track(frame);
    const TrackedFrame got = vulkan.track(frame);
    const double e = scene.max_vertex_error(got.state, want.state);
    EXPECT_LE(e, kMaxVertexError) << "frame " << f;
    EXPECT_EQ(got.success, want.success) << "frame " << f;
    EXPECT_NEAR(got.normalized_residual, want.normalized_residual, 1e-3) << "frame " << f;
    worst = std::max(worst, e);
    worst_truth = std::max(worst_truth, scene.max_vertex_error(want.state, trajectory(rest, f, 0.0f)));
  }
  std::printf("1 stream, %d frames: worst vertex difference %.3g of the face width (CPU track vs truth: %.3g)\n",
              kFrames, worst, worst_truth);
}

// Where full steps (eq. 10) oscillate: at ±35° of yaw with the jaw opening,
// the update's local gain reaches 2–4, and with full steps and one G per
// stage (the defaults until 22 Dec; CCA_TEST_PAPER_STEPS=1 runs them) the two
// backends' tracks of this sequence part by 8.1e-3 of the face width (seed
// 8: 3.5e-2) within 30 frames, and the CPU track is up to 13% off the truth.
// The defaults (damped steps, the refinement, motion prediction;
// docs/TRACKING.md "Refinement") keep them within the 1e-3 bound: measured
// 3.7e-7, 3.1% off the truth at worst. 640×480, as users' video: at 360×288
// the parting stays below the bound even with full steps.
TEST_F(TrackingTest, LargeYawAndAnOpeningJawFollowTheCpuTrack) {
  constexpr int kDemandingFrames = 62;  // past the turn to 35° and most of the way back
  FaceScene scene({640, 480}, 7);
  const State rest = scene.rest(640.0f / 3.0f);
  const cv::Mat first = scene.grey_at(demanding_motion(rest, 0));
  const auto layouts = test_layouts();
  TrackerOptions options;  // the defaults
  if (std::getenv("CCA_TEST_PAPER_STEPS")) {  // how the bound was shown to fail
    options.first_step = options.step = 1.0f;
    options.refinement.scale = 0.0f;
    options.motion_prediction = 0.0f;
  }
  Tracker cpu(scene.geometry(), scene.camera(), demanding_motion(rest, 0), first, options, layouts);
  Tracker vulkan(scene.geometry(), scene.camera(), demanding_motion(rest, 0), first, options, layouts,
                 make_backend(layouts));
  double worst = 0, worst_truth = 0;
  for (int f = 1; f < kDemandingFrames; ++f) {
    const State truth = demanding_motion(rest, f);
    const cv::Mat frame = scene.grey_at(truth);
    const TrackedFrame want = cpu.track(frame);
    const TrackedFrame got = vulkan.track(frame);
    const double e = scene.max_vertex_error(got.state, want.state);
    EXPECT_LE(e, kMaxVertexError) << "frame " << f;
    EXPECT_EQ(got.success, want.success) << "frame " << f;
    worst = std::max(worst, e);
    worst_truth = std::max(worst_truth, scene.max_vertex_error(want.state, truth));
  }
  std::printf("±35° yaw with the jaw opening, %d frames: worst vertex difference %.3g of the face width "
              "(CPU track vs truth: %.3g)\n",
              kDemandingFrames, worst, worst_truth);
}

TEST_F(TrackingTest, SeveralStreamsOfDifferentSizesFollowTheCpuTrack) {
  // Four streams: two sizes, different motions (phases), advanced together.
  std::vector<FaceScene> scenes;
  scenes.emplace_back(cv::Size{360, 288}, 3);
  scenes.emplace_back(cv::Size{357, 283}, 4);
  scenes.emplace_back(cv::Size{360, 288}, 5);
  scenes.emplace_back(cv::Size{357, 283}, 6);
  const auto layouts = test_layouts();
  MultiTracker cpu({}, std::make_unique<CpuBackend>(layouts), layouts);
  MultiTracker vulkan({}, make_backend(layouts), layouts);
  std::vector<State> rest;
  for (std::size_t s = 0; s < scenes.size(); ++s) {
    rest.push_back(scenes[s].rest(s % 2 ? 110.0f : 125.0f));
    const State b0 = trajectory(rest[s], 0, 0.7f * static_cast<float>(s));
    const cv::Mat first = scenes[s].grey_at(b0);
    cpu.add_stream(scenes[s].geometry(), scenes[s].camera(), b0, first);
    vulkan.add_stream(scenes[s].geometry(), scenes[s].camera(), b0, first);
  }
  std::vector<double> worst(scenes.size(), 0.0);
  for (int f = 1; f < kFrames; ++f) {
    std::vector<cv::Mat> frames;
    for (std::size_t s = 0; s < scenes.size(); ++s)
      frames.push_back(scenes[s].grey_at(trajectory(rest[s], f, 0.7f * static_cast<float>(s))));
    const auto want = cpu.track(frames);
    const auto got = vulkan.track(frames);
    for (std::size_t s = 0; s < scenes.size(); ++s) {
      const double e = scenes[s].max_vertex_error(got[s].state, want[s].state);
      EXPECT_LE(e, kMaxVertexError) << "stream " << s << " frame " << f;
      EXPECT_EQ(got[s].success, want[s].success) << "stream " << s << " frame " << f;
      worst[s] = std::max(worst[s], e);
    }
  }
  for (std::size_t s = 0; s < scenes.size(); ++s)
    std::printf("stream %zu of %zu, %d frames: worst vertex difference %.3g of the face width\n", s, scenes.size(),
                kFrames, worst[s]);
}

}  // namespace
}  // namespace face::testing
