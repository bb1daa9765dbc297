// Names and versions of the public types, from the tables the tracker itself uses.
#include "cca_tracker/types.h"
#include "cca_tracker/version.h"

#include "model/face_state.h"
#include "track/tracked_frame.h"

namespace cca_tracker {

static_assert(kPoseSize == face::kPoseSize && kAnimationSize == face::kAnimationSize);

const std::array<std::string_view, kPoseSize>& pose_names() { return face::kPoseNames; }

const std::array<std::string_view, kAnimationSize>& animation_unit_names() {
  static const std::array<std::string_view, kAnimationSize> names = [] {
    std::array<std::string_view, kAnimationSize> out;
    for (int k = 0; k < kAnimationSize; ++k) out[k] = face::kTrackedUnits[k].csv_name;
    return out;
  }();
  return names;
}

std::string_view to_string(LossReason reason) {
  switch (reason) {
    case LossReason::kNone: return face::to_string(face::LossReason::kNone);
    case LossReason::kNumeric: return face::to_string(face::LossReason::kNumeric);
    case LossReason::kImplausiblePose: return face::to_string(face::LossReason::kImplausiblePose);
    case LossReason::kOutOfFrame: return face::to_string(face::LossReason::kOutOfFrame);
    case LossReason::kResidual: return face::to_string(face::LossReason::kResidual);
  }
  return "unknown";
}

std::string version() { return CCA_TRACKER_VERSION; }

}  // namespace cca_tracker
