#include "api/results.h"

#include <stdexcept>
#include <string>

namespace cca_tracker::detail {

LossReason public_loss(face::LossReason reason) {
  switch (reason) {
    case face::LossReason::kNone: return LossReason::kNone;
    case face::LossReason::kNumeric: return LossReason::kNumeric;
    case face::LossReason::kImplausiblePose: return LossReason::kImplausiblePose;
    case face::LossReason::kOutOfFrame: return LossReason::kOutOfFrame;
    case face::LossReason::kResidual: return LossReason::kResidual;
    case face::LossReason::kTraining: break;  // the API waits for every stream's model
  }
  throw std::logic_error("internal: a frame that was not tracked (" + std::string(face::to_string(reason)) +
                         ") reached the API");
}

FrameResult frame_result(const face::TrackedFrame& t, int frame, int face_id, std::span<const Eigen::Vector2f> vertices) {
  FrameResult r;
  r.frame = frame;
  r.face_id = face_id;
  r.success = t.success;
  r.confidence = t.confidence;
  r.loss = public_loss(t.loss);
  for (int k = 0; k < kPoseSize; ++k) r.pose[k] = t.state[k];
  for (int k = 0; k < kAnimationSize; ++k) r.animation[k] = t.state[kPoseSize + k];
  r.vertices.reserve(vertices.size());
  for (const Eigen::Vector2f& v : vertices) r.vertices.push_back({v.x(), v.y()});
  r.relocated = t.relocated;
  r.retrained = t.retrained;
  return r;
}

}  // namespace cca_tracker::detail
