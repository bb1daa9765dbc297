// The trajectory: deterministic, within the requested bounds, smooth.

#include "synth/trajectory.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace face::synth {
namespace {

State rest() {
  State b = State::Zero();
  b[kTy] = 0.1f;
  b[kTz] = 3.7f;
  return b;
}

constexpr float kFaceWidth = 1.22f;

TEST(Trajectory, SameSeedSameStatesOtherSeedOther) {
  TrajectoryOptions options;
  const auto a = make_trajectory(options, rest(), kFaceWidth), b = make_trajectory(options, rest(), kFaceWidth);
  options.seed = 2;
  const auto c = make_trajectory(options, rest(), kFaceWidth);
  ASSERT_EQ(a.size(), 300u);
  float difference = 0.0f;
  for (size_t f = 0; f < a.size(); ++f) {
    ASSERT_EQ(a[f], b[f]) << "frame " << f;
    difference = std::max(difference, (a[f] - c[f]).cwiseAbs().maxCoeff());
  }
  EXPECT_GT(difference, 1.0f);
}

TEST(Trajectory, StaysWithinTheBoundsAndUsesThem) {
  TrajectoryOptions options;
  options.frames = 500;
  options.max_yaw_deg = 35.0f;
  options.max_pitch_deg = 15.0f;
  options.max_roll_deg = 12.0f;
  options.blink_rate = 0.5f;
  for (std::uint32_t seed : {1u, 2u, 3u, 4u}) {
    options.seed = seed;
    const auto states = make_trajectory(options, rest(), kFaceWidth);
    EXPECT_EQ(states[0], rest());
    State largest = State::Zero();
    for (const State& b : states) largest = largest.cwiseMax((b - rest()).cwiseAbs());
    const float bound[kPoseSize] = {15.0f, 35.0f, 12.0f, 0.2f * kFaceWidth, 0.1f * kFaceWidth, 0.15f * 3.7f};
    for (int k = 0; k < kPoseSize; ++k) {
      EXPECT_LE(largest[k], bound[k] * 1.0001f) << "seed " << seed << " pose " << k;
      EXPECT_GE(largest[k], bound[k] * 0.3f) << "seed " << seed << " pose " << k << " hardly moves";
    }
    const auto& ranges = expression_ranges();
    for (const State& b : states)
      for (int k = 0; k < kAnimationSize; ++k) {
        const float lo = ranges[k].lo, hi = kPoseSize + k == kEyesClosed ? 1.0f : ranges[k].hi;
        ASSERT_GE(b[kPoseSize + k], lo - 1e-6f) << "unit " << k;
        ASSERT_LE(b[kPoseSize + k], hi + 1e-6f) << "unit " << k;
      }
    float most_closed = 0.0f;
    for (const State& b : states) most_closed = std::max(most_closed, b[kEyesClosed]);
    EXPECT_GT(most_closed, 0.9f) << "seed " << seed << ": no full blink in 20 s";
  }
}

TEST(Trajectory, FrameToFrameChangeIsBounded) {
  TrajectoryOptions options;
  options.frames = 400;
  options.max_yaw_deg = 35.0f;
  const auto states = make_trajectory(options, rest(), kFaceWidth);
  const double fps = options.fps, two_pi = 2.0 * std::numbers::pi;
  const float pose_bound[kPoseSize] = {10.0f, 35.0f, 10.0f, 0.2f * kFaceWidth, 0.1f * kFaceWidth, 0.15f * 3.7f};
  const auto& ranges = expression_ranges();
  for (size_t f = 1; f < states.size(); ++f) {
    const State step = (states[f] - states[f - 1]).cwiseAbs();
    for (int k = 0; k < kPoseSize; ++k)
      ASSERT_LE(step[k], pose_bound[k] * two_pi / (options.pose_min_period_s * fps) + 1e-5) << "frame " << f;
    for (int k = 0; k < kAnimationSize; ++k) {
      const double range = std::max(ranges[k].hi, -ranges[k].lo);
      double bound = range * two_pi / (options.expression_min_period_s * fps);
      if (kPoseSize + k == kEyesClosed) bound += std::numbers::pi / (kBlinkSeconds * fps);
      ASSERT_LE(step[kPoseSize + k], bound + 1e-5) << "frame " << f << " unit " << k;
    }
  }
}

TEST(Trajectory, NoAnimationNoBlinksMeansAStillFace) {
  TrajectoryOptions options;
  options.animation = 0.0f;
  options.blink_rate = 0.0f;
  for (const State& b : make_trajectory(options, rest(), kFaceWidth))
    EXPECT_EQ(b.tail<kAnimationSize>(), rest().tail<kAnimationSize>());
}

// --start-time: frame f of a motion started S seconds in is frame f + S·fps
// of the motion from rest (blinks included); frame 0 is then neither frontal
// nor neutral.
TEST(Trajectory, AStartTimeShiftsTheMotion) {
  TrajectoryOptions from_rest;
  from_rest.frames = 350;
  const auto whole = make_trajectory(from_rest, rest(), kFaceWidth);
  TrajectoryOptions later = from_rest;
  later.frames = 300;
  later.start_s = 2.0;
  const auto shifted = make_trajectory(later, rest(), kFaceWidth);
  ASSERT_EQ(shifted.size(), 300u);
  for (size_t f = 0; f < shifted.size(); ++f)
    ASSERT_LT((shifted[f] - whole[f + 50]).cwiseAbs().maxCoeff(), 1e-4f) << "frame " << f;
  EXPECT_GT((shifted[0] - rest()).head<3>().cwiseAbs().maxCoeff(), 0.5f) << "frame 0 is turned";
  EXPECT_GT((shifted[0] - rest()).tail<kAnimationSize>().cwiseAbs().maxCoeff(), 0.05f) << "and not neutral";
}

TEST(Trajectory, CheckRejectsNonsense) {
  const auto rejects = [](auto change) {
    TrajectoryOptions options;
    change(options);
    EXPECT_THROW(options.Check(), std::invalid_argument);
  };
  rejects([](TrajectoryOptions& o) { o.frames = -3; });
  rejects([](TrajectoryOptions& o) { o.frames = 0; });
  rejects([](TrajectoryOptions& o) { o.max_yaw_deg = 81.0f; });
  rejects([](TrajectoryOptions& o) { o.max_pitch_deg = -1.0f; });
  rejects([](TrajectoryOptions& o) { o.fps = 0.0; });
  rejects([](TrajectoryOptions& o) { o.animation = NAN; });
  rejects([](TrajectoryOptions& o) { o.blink_rate = -0.1f; });
  rejects([](TrajectoryOptions& o) { o.start_s = -1.0; });
  EXPECT_NO_THROW(TrajectoryOptions{}.Check());
}

}  // namespace
}  // namespace face::synth
