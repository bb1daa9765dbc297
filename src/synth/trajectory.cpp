#include "synth/trajectory.h"

#include "synth/smooth_signal.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace face::synth {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

}  // namespace

void TrajectoryOptions::Check() const {
  require(frames >= 1, "--frames must be at least 1 (got " + std::to_string(frames) + ")");
  require(frames <= 1000000, "--frames must be at most 1000000");
  require(fps > 0.0 && fps <= 1000.0, "--fps must be in (0, 1000]");
  require(max_yaw_deg >= 0.0f && max_yaw_deg <= 80.0f, "--max-yaw must be in [0, 80] degrees");
  require(max_pitch_deg >= 0.0f && max_pitch_deg <= 60.0f, "--max-pitch must be in [0, 60] degrees");
  require(max_roll_deg >= 0.0f && max_roll_deg <= 90.0f, "--max-roll must be in [0, 90] degrees");
  require(max_shift >= 0.0f && max_shift <= 2.0f, "--max-shift must be in [0, 2] face widths");
  require(depth_change >= 0.0f && depth_change <= 0.6f, "--depth-change must be in [0, 0.6]");
  require(animation >= 0.0f && animation <= 1.5f, "--animation must be in [0, 1.5]");
  require(blink_rate >= 0.0f && blink_rate <= 2.0f, "--blink-rate must be in [0, 2] blinks per second");
  require(pose_min_period_s > 0.0f && expression_min_period_s > 0.0f, "motion periods must be positive");
  require(start_s >= 0.0 && start_s <= 3600.0, "--start-time must be in [0, 3600] seconds");
}

const std::array<UnitRange, kAnimationSize>& expression_ranges() {
  static const std::array<UnitRange, kAnimationSize> ranges{{
      {0.0f, 0.6f},     // upper_lip_raiser
      {0.0f, 0.7f},     // jaw_drop
      {-0.3f, 0.5f},    // mouth_stretch
      {-0.3f, 0.5f},    // lip_corner_depressor
      {-0.5f, 0.5f},    // brow_lowerer
      {0.0f, 0.6f},     // outer_brow_raiser
      {0.0f, 0.25f},    // eyes_closed (a slight squint; blinks go to 1)
      {-0.04f, 0.04f},  // yaw_left_eyeball
      {-0.04f, 0.04f},  // yaw_right_eyeball
  }};
  return ranges;
}

std::vector<State> make_trajectory(const TrajectoryOptions& options, const State& rest, float face_width) {
  options.Check();
  Uniform uniform(options.seed);
  const auto signals = [&](float period) {
    std::vector<SmoothSignal> out;
    for (int k = 0; k < kStateSize; ++k) out.emplace_back(uniform, period);
    return out;
  };
  const std::vector<SmoothSignal> pose = signals(options.pose_min_period_s);
  const std::vector<SmoothSignal> expression = signals(options.expression_min_period_s);
  const std::array<float, kPoseSize> pose_amplitude{options.max_pitch_deg,
                                                    options.max_yaw_deg,
                                                    options.max_roll_deg,
                                                    options.max_shift * face_width,
                                                    0.5f * options.max_shift * face_width,
                                                    options.depth_change * rest[kTz]};
  // Blink start times: a Poisson process, none in the first half second.
  std::vector<double> blinks;
  const double duration_s = options.start_s + options.frames / options.fps;
  if (options.blink_rate > 0.0f)
    for (double t = 0.5 - std::log(1.0 - uniform()) / options.blink_rate; t < duration_s;
         t += kBlinkSeconds - std::log(1.0 - uniform()) / options.blink_rate)
      blinks.push_back(t);

  std::vector<State> states(options.frames, rest);
  const auto& ranges = expression_ranges();
  for (int f = 0; f < options.frames; ++f) {
    const double t = options.start_s + f / options.fps;
    State& b = states[f];
    for (int k = 0; k < kPoseSize; ++k) b[k] = rest[k] + static_cast<float>(pose_amplitude[k] * pose[k](t));
    for (int k = 0; k < kAnimationSize; ++k) {
      // Positive half of the signal towards hi, negative half towards lo.
      const double v = expression[k](t);
      const float range = v >= 0.0 ? ranges[k].hi : -ranges[k].lo;
      b[kPoseSize + k] = rest[kPoseSize + k] + options.animation * range * static_cast<float>(v);
    }
    b[kYawRightEyeball] = b[kYawLeftEyeball];  // the eyes look the same way
    float blink = 0.0f;
    for (double start : blinks)
      if (t >= start && t < start + kBlinkSeconds)
        blink = static_cast<float>(0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * (t - start) / kBlinkSeconds));
    b[kEyesClosed] = std::max(b[kEyesClosed], blink);
  }
  return states;
}

}  // namespace face::synth
