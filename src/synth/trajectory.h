#pragma once
// A smooth state trajectory for synthetic sequences: every pose parameter and
// expression unit is a sum of sinusoids with random frequencies and phases
// (deterministic for the seed) that starts at the rest state, and eyes_closed
// adds blinks. Bounds are hard: |value − rest| never exceeds the amplitude.

#include "model/face_state.h"

#include <array>
#include <cstdint>
#include <vector>

namespace face::synth {

struct TrajectoryOptions {
  int frames = 300;                      // sequence length in frames
  double fps = 25.0;                     // frame rate: converts the periods below into frames
  std::uint32_t seed = 1;                // same seed, same trajectory
  float max_yaw_deg = 20.0f;             // bound on |ry|: the tracker's SFI_1 side panels cover about ±35°
  float max_pitch_deg = 10.0f;           // bound on |rx|
  float max_roll_deg = 10.0f;            // bound on |rz|
  float max_shift = 0.2f;                // bound on |tx| as a fraction of the face width (|ty| half of it)
  float depth_change = 0.15f;            // bound on |tz − tz_rest| as a fraction of tz_rest
  float animation = 1.0f;                // scales every expression unit's range (0: a still face)
  float blink_rate = 0.25f;              // blinks per second (0: none); people blink every 2-10 s
  float pose_min_period_s = 3.0f;        // fastest head motion component: bounds per-frame change
  float expression_min_period_s = 1.5f;  // fastest expression component
  // Seconds into the motion at frame 0. At 0 frame 0 is the rest state
  // (frontal, neutral): a start that flatters every prior towards level and
  // neutral (--init auto's), so their evaluation starts mid-motion.
  double start_s = 0.0;

  void Check() const;  // throws std::invalid_argument with a one-line reason
};

// Range of each tracked unit (state order) at animation = 1, chosen by looking
// at rendered frames: beyond these Candide's mesh folds or the face looks wrong.
struct UnitRange {
  float lo, hi;
};
const std::array<UnitRange, kAnimationSize>& expression_ranges();

// Duration of one blink in seconds (close and reopen).
inline constexpr float kBlinkSeconds = 0.3f;

// States for frames 0..frames−1, at times start_s + frame/fps of the motion
// about `rest` (the caller's frontal, neutral state at the chosen depth; frame
// 0 is `rest` when start_s = 0). `face_width` sets the shift scale.
std::vector<State> make_trajectory(const TrajectoryOptions& options, const State& rest, float face_width);

}  // namespace face::synth
