// The tracker on rendered frames whose true state is known exactly.
#include "face_scene.h"
#include "test_data.h"
#include "test_scoring.h"
#include "init/init_fit.h"
#include "track/tracker.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace face {
namespace {

// The rendered face of tests/support, 360×288, texture seed 3.
class Scene : public testing::FaceScene {
 public:
  Scene() : FaceScene(cv::Size(360, 288), 3) {}
  // Mean vertex distance between two states, as a fraction of the face width on screen.
  double vertex_error(const State& a, const State& b) const {
    return testing::vertex_error(geometry(), camera(), a, b);
  }
};

State start_state() {
  State b = State::Zero();
  b[kTz] = 3.6f;  // the face about 120 px wide in a 360×288 frame
  return b;
}

// A smooth head motion with mouth and brow activity and one blink.
State trajectory(int frame) {
  const float t = static_cast<float>(frame) / 25.0f;
  constexpr float k2pi = 2.0f * std::numbers::pi_v<float>;
  State b = start_state();
  b[kRy] = 15.0f * std::sin(k2pi * t / 2.4f);
  b[kRx] = 6.0f * std::sin(k2pi * t / 3.1f + 0.5f);
  b[kRz] = 5.0f * std::sin(k2pi * t / 2.7f + 1.0f);
  b[kTx] = 0.08f * std::sin(k2pi * t / 3.3f);
  b[kTy] = 0.05f * std::sin(k2pi * t / 2.9f + 2.0f);
  b[kTz] = 3.6f + 0.15f * std::sin(k2pi * t / 4.0f);
  b[kJawDrop] = 0.25f * (1.0f - std::cos(k2pi * t / 1.3f));
  b[kBrowLowerer] = 0.2f * std::sin(k2pi * t / 1.9f);
  b[kEyesClosed] = std::exp(-std::pow((t - 1.2f) / 0.08f, 2.0f));
  return b;
}

TEST(Tracker, StaysPutOnTheTrainingFrame) {
  const Scene scene;
  const cv::Mat frame = scene.grey_at(start_state());
  Tracker tracker(scene.geometry(), scene.camera(), start_state(), frame, {});
  const TrackedFrame t = tracker.track(frame);
  EXPECT_TRUE(t.success);
  EXPECT_LT(scene.vertex_error(t.state, start_state()), 1e-3);
  EXPECT_LT(t.normalized_residual, 0.05f);
}

TEST(Tracker, RecoversAKnownDisplacementInEveryVariant) {
  const Scene scene;
  const cv::Mat first = scene.grey_at(start_state());
  State moved = start_state();
  moved[kRy] = 6.0f;
  moved[kRx] = -3.0f;
  moved[kTx] = 0.05f;
  const cv::Mat frame = scene.grey_at(moved);
  for (int variant : {1, 2, 3}) {
    TrackerOptions options;
    options.variant = variant;
    Tracker tracker(scene.geometry(), scene.camera(), start_state(), first, options);
    const double before = scene.vertex_error(start_state(), moved);
    const TrackedFrame t = tracker.track(frame);
    EXPECT_LT(scene.vertex_error(t.state, moved), before / 5) << "variant " << variant;
    EXPECT_NEAR(t.state[kRy], 6.0f, 1.5f) << "variant " << variant;
  }
}

TEST(Tracker, MovesTheEyelidsTowardsTheTruthInEveryVariant) {
  // A weak bound on purpose: a closing lid stretches texture
  // rather than moving it, which a linear model learned from mesh moves over
  // one frame reads only in part (the note has the figures, and those
  // of the brow units, which variant 3 recovers worse still). The jaw
  // is left out: opening the mouth uncovers a cavity that Candide has no
  // triangles for; the 60-frame sequence below still moves it.
  const Scene scene;
  const cv::Mat first = scene.grey_at(start_state());
  for (const auto& [unit, value] : {std::pair{kEyesClosed, 0.3f}}) {
    State moved = start_state();
    moved[unit] = value;
    const cv::Mat frame = scene.grey_at(moved);
    for (int variant : {1, 2, 3}) {
      TrackerOptions options;
      options.variant = variant;
      Tracker tracker(scene.geometry(), scene.camera(), start_state(), first, options);
      TrackedFrame t;
      for (int k = 0; k < 3; ++k) t = tracker.track(frame);
      EXPECT_LT(std::abs(t.state[unit] - value), 0.6f * value) << "unit " << unit << " variant " << variant;
    }
  }
}

// Talking lowers the upper lip below where it sat at the start (on the
// talking face dlib puts it lower than on frame 0 in 70% of the frames), and a
// start's animation units are themselves off by 0.1-0.3. The tracker must
// read such a lip, not hold it at a limit near the start's value.
TEST(Tracker, ReadsAnUpperLipLoweredBelowItsStart) {
  const Scene scene;
  State start = start_state();
  start[kJawDrop] = 0.3f;  // the lips apart, so that a lower upper lip does not cross the lower one
  State lowered = start;
  lowered[kUpperLipRaiser] = -0.45f;
  Tracker tracker(scene.geometry(), scene.camera(), start, scene.grey_at(start), {});
  TrackedFrame t;
  for (int f = 1; f <= 10; ++f) {
    State b = start;
    b[kUpperLipRaiser] = lowered[kUpperLipRaiser] * std::min(1.0f, static_cast<float>(f) / 5.0f);
    t = tracker.track(scene.grey_at(b));
  }
  std::printf("upper lip raiser read %.3f (truth %.2f), jaw drop %.3f (truth %.2f)\n", t.state[kUpperLipRaiser],
              lowered[kUpperLipRaiser], t.state[kJawDrop], lowered[kJawDrop]);
  EXPECT_TRUE(t.success);
  EXPECT_NEAR(t.state[kUpperLipRaiser], lowered[kUpperLipRaiser], 0.1f);
  EXPECT_LT(scene.vertex_error(t.state, lowered), 0.01);
}

// A closing lid hides what x_ref holds, and the eyes' G reads it at a
// fraction of the closure; damped steps (0.4) then leave a blink half read
// by the end of its frames. The eyes' stage at full steps reads more of it
// and comes back to the open eye when the blink is over.
TEST(Tracker, TheEyesOwnStepReadsMoreOfABlink) {
  const Scene scene;
  const State start = start_state();
  constexpr float kClosure[] = {0.0f, 0.0f, 0.45f, 0.85f, 1.0f, 1.0f, 0.8f, 0.4f, 0.1f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f};
  auto blink = [&](float eyes_step, float& peak, float& after, float& missed) {
    TrackerOptions options;
    options.eyes_step = eyes_step;
    Tracker tracker(scene.geometry(), scene.camera(), start, scene.grey_at(start), options);
    peak = -1.0f;
    missed = 0.0f;
    TrackedFrame t;
    for (float closure : kClosure) {
      State b = start;
      b[kEyesClosed] = closure;
      t = tracker.track(scene.grey_at(b));
      EXPECT_TRUE(t.success);
      EXPECT_LT(scene.vertex_error(t.state, b), 0.01) << "eyes step " << eyes_step << ", closure " << closure;
      peak = std::max(peak, t.state[kEyesClosed]);
      missed += std::abs(t.state[kEyesClosed] - closure);
    }
    after = t.state[kEyesClosed];
  };
  float damped_peak = 0, damped_after = 0, damped_missed = 0, own_peak = 0, own_after = 0, own_missed = 0;
  blink(0.0f, damped_peak, damped_after, damped_missed);
  blink(1.0f, own_peak, own_after, own_missed);
  std::printf("blink peak read %.3f with damped steps, %.3f with the eyes' own full step (truth 1); after it %.3f / "
              "%.3f; closure missed, summed over the frames: %.3f / %.3f\n",
              damped_peak, own_peak, damped_after, own_after, damped_missed, own_missed);
  EXPECT_GT(own_peak, damped_peak + 0.05f);
  EXPECT_LT(own_missed, 0.85f * damped_missed);
  EXPECT_LT(own_peak, 1.1f);
  EXPECT_NEAR(own_after, 0.0f, 0.05f);
}

TEST(Tracker, FollowsASixtyFrameSequence) {
  const Scene scene;
  Tracker tracker(scene.geometry(), scene.camera(), trajectory(0), scene.grey_at(trajectory(0)), {});
  double worst = 0, sum = 0;
  for (int f = 1; f < 60; ++f) {
    const TrackedFrame t = tracker.track(scene.grey_at(trajectory(f)));
    const double e = scene.vertex_error(t.state, trajectory(f));
    EXPECT_TRUE(t.success) << "frame " << f;
    worst = std::max(worst, e);
    sum += e;
  }
  EXPECT_LT(sum / 59, 0.02);  // the target: mean vertex error ≤ 2% of the face width
  EXPECT_LT(worst, 0.05);
}

TEST(Tracker, MarksAFrameWithoutAFaceAsLost) {
  const Scene scene;
  Tracker tracker(scene.geometry(), scene.camera(), start_state(), scene.grey_at(start_state()), {});
  cv::Mat noise(288, 360, CV_8UC1);
  cv::RNG(9).fill(noise, cv::RNG::UNIFORM, 0, 256);
  const TrackedFrame t = tracker.track(noise);
  EXPECT_FALSE(t.success);
  EXPECT_LT(t.confidence, 0.5f);
}

TEST(InitFit, RecoversThePoseFromProjectedVertices) {
  const Scene scene;
  State truth = start_state();
  truth[kRy] = 12.0f;
  truth[kRz] = -6.0f;
  truth[kTx] = 0.1f;
  truth[kJawDrop] = 0.3f;
  InitSpec spec;
  spec.camera = scene.camera();
  std::vector<Eigen::Vector2f> points;
  scene.geometry().vertices_in_image(truth, scene.camera(), points);
  spec.vertices_2d = points;
  const InitialFace init = resolve_init(spec, testing::candide(), {360, 288});
  EXPECT_LT(init.fit_rms_px, 0.5f);
  EXPECT_NEAR(init.state[kRy], 12.0f, 1.0f);
  EXPECT_NEAR(init.state[kRz], -6.0f, 0.5f);
  EXPECT_NEAR(init.state[kTz], truth[kTz], 0.1f);
  EXPECT_NEAR(init.state[kJawDrop], 0.3f, 0.05f);
}

TEST(InitFit, RejectsAnInitWithNothingToFit) {
  EXPECT_THROW(resolve_init(InitSpec{}, testing::candide(), {360, 288}), std::invalid_argument);
}

}  // namespace
}  // namespace face
