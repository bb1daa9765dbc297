#pragma once
// Where the state b may go: animation values that keep Candide a valid
// expression, and the training perturbation ranges of the paper's section 4
// (±20° rotation, ±10.5% of the face width in translation).

#include "model/face_state.h"

namespace face {

struct AnimationRange { float lo, hi; };

// Valid absolute values per tracked unit, state order (kPoseSize + k). The
// upper lip goes down to −0.6: a start's units are off by 0.1–0.3, and a
// talking mouth's upper lip sits below its start most of the time (on the
// talking face, a limit of −0.2 was met and the lip then ran to 0.8: see
// docs/TALKING-FACE.md, "The upper lip raiser sits at its limits").
inline constexpr AnimationRange kAnimationRange[kAnimationSize] = {
    {-0.6f, 0.8f},    // upper_lip_raiser
    {-0.2f, 1.0f},    // jaw_drop
    {-0.6f, 0.8f},    // mouth_stretch
    {-0.6f, 0.8f},    // lip_corner_depressor
    {-0.8f, 0.8f},    // brow_lowerer
    {-0.5f, 0.8f},    // outer_brow_raiser
    {-0.3f, 1.2f},    // eyes_closed
    {-0.08f, 0.08f},  // yaw_left_eyeball (moves the pupil a whole unit per unit)
    {-0.08f, 0.08f},  // yaw_right_eyeball
};

// Largest training perturbation of each state entry around b0.
struct PerturbationScale {
  float rotation_deg = 20.0f;
  float translation_face_widths = 0.105f;  // tx, ty; tz as the same fraction of depth
  float animation[kAnimationSize] = {0.5f, 0.6f, 0.5f, 0.5f, 0.5f, 0.5f, 0.9f, 0.04f, 0.04f};
};

// Every range of `s` times `factor`.
inline PerturbationScale scaled(PerturbationScale s, float factor) {
  s.rotation_deg *= factor;
  s.translation_face_widths *= factor;
  for (float& a : s.animation) a *= factor;
  return s;
}

// A state the tracker can pose: finite, with the face in front of the camera.
// A numeric fault otherwise (track/loss_check.h).
inline bool is_usable(const State& b) { return b.allFinite() && b[kTz] > 0.0f; }

inline State clamp_animation(State b) {
  for (int k = 0; k < kAnimationSize; ++k) {
    float& v = b[kPoseSize + k];
    v = v < kAnimationRange[k].lo ? kAnimationRange[k].lo : (v > kAnimationRange[k].hi ? kAnimationRange[k].hi : v);
  }
  return b;
}

}  // namespace face
