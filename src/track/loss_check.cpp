#include "track/loss_check.h"

#include <cmath>

namespace face {

LossReason assess_frame(const TrackedFrame& frame, const TrackerOptions& options, const Camera& camera,
                        cv::Size frame_size, float rest_depth) {
  const State& b = frame.state;
  if (!is_usable(b)) return LossReason::kNumeric;
  const LossLimits& limits = options.loss;
  for (int axis : {kRx, kRy, kRz})
    if (std::abs(b[axis]) > limits.max_rotation_deg) return LossReason::kImplausiblePose;
  const float depth_ratio = b[kTz] / rest_depth;
  if (depth_ratio < limits.min_depth_ratio || depth_ratio > limits.max_depth_ratio)
    return LossReason::kImplausiblePose;
  // The model's origin lies inside the head, near the nose: when it projects
  // outside the image, most of the face does too.
  const Eigen::Vector2f centre = camera.project({b[kTx], b[kTy], b[kTz]});
  if (!(centre.x() >= -0.5f && centre.y() >= -0.5f && centre.x() <= static_cast<float>(frame_size.width) - 0.5f &&
        centre.y() <= static_cast<float>(frame_size.height) - 0.5f))
    return LossReason::kOutOfFrame;
  if (frame.valid_fraction < options.min_valid_fraction) return LossReason::kOutOfFrame;
  if (!(frame.normalized_residual <= options.lost_residual)) return LossReason::kResidual;
  return LossReason::kNone;
}

}  // namespace face
