#pragma once
// The tracker's answer for a frame as the public FrameResult.

#include "cca_tracker/types.h"
#include "track/tracked_frame.h"

#include <Eigen/Core>

#include <span>

namespace cca_tracker::detail {

// Throws std::logic_error for a frame that was not tracked because its model
// was still training (the API waits for every model; it never gets one).
LossReason public_loss(face::LossReason reason);
// `vertices`: the face's vertices in the image at t.state.
FrameResult frame_result(const face::TrackedFrame& t, int frame, int face_id, std::span<const Eigen::Vector2f> vertices);

}  // namespace cca_tracker::detail
