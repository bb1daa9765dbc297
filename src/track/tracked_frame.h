#pragma once
// What the tracker says about one frame.

#include "model/face_state.h"

namespace face {

struct TrackedFrame {
  State state = State::Zero();
  bool success = true;
  float confidence = 1.0f;        // 1 − normalized residual / √2, clamped to [0, 1]; halved when lost
  float normalized_residual = 0;  // SFI_1: rms(x − x_ref) / std(x_ref), valid pixels
  float valid_fraction = 1;       // SFI_1 pixels that could be sampled
};

}  // namespace face
