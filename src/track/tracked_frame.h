#pragma once
// What the tracker says about one frame.

#include "model/face_state.h"

#include <string_view>

namespace face {

// Why a frame was marked success = 0 (track/loss_check.h), or kTraining: it
// was not tracked at all, because the stream's model (first or retrained)
// was still being trained (MultiTracker::untracked).
enum class LossReason { kNone, kNumeric, kImplausiblePose, kOutOfFrame, kResidual, kTraining };

constexpr std::string_view to_string(LossReason reason) {
  switch (reason) {
    case LossReason::kNone: return "none";
    case LossReason::kNumeric: return "non-finite state";
    case LossReason::kImplausiblePose: return "implausible pose";
    case LossReason::kOutOfFrame: return "face outside the frame";
    case LossReason::kResidual: return "appearance does not match";
    case LossReason::kTraining: return "not tracked: the model is still training";
  }
  return "unknown";
}

struct TrackedFrame {
  State state = State::Zero();
  bool success = true;
  LossReason loss = LossReason::kNone;  // why success is 0
  float confidence = 1.0f;        // 1 − normalized residual / √2, clamped to [0, 1]; halved when lost
  float normalized_residual = 0;  // SFI_1: rms(x − x_ref) / std(x_ref), valid pixels
  float valid_fraction = 1;       // SFI_1 pixels that could be sampled
  // SFI_1's regions (sfi/sfi_regions.h) with enough pixels and contrast to be
  // judged, those whose correlation with x_ref fell below the threshold
  // (an occluder, a lost face), and the lowest correlation of the judged ones.
  int judged_regions = 0;
  int mismatched_regions = 0;
  float worst_region_correlation = 1;
  // The same over the regions a grazing training view leaves unjudged too
  // (RegionLossOptions::min_training_visibility): x_ref follows the frame only
  // where it is high, so that a reference is not taught a side it never saw
  // squarely while the track may be off there.
  float worst_update_correlation = 1;
  // This frame started from a re-detected face: after a loss, or on the
  // frame after such a relocation (MultiTracker's redetect).
  bool relocated = false;
  bool retrained = false;         // G and x_ref were learned again on this frame
};

}  // namespace face
