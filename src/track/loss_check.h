#pragma once
// Whether a tracked frame can be trusted. The paper marks nothing; a tracker
// run on real video must notice when it has lost the face (an occlusion, the
// face leaving the frame, a cut) so that it stops teaching x_ref the
// background and can look for the face again. Evidence, cheapest first: a
// non-finite state, a pose no head takes, the face's centre outside the
// frame, too few SFI_1 pixels inside it, and the normalized SFI_1 residual
// (docs/TRACKING.md says how its threshold was chosen).

#include "geometry/camera.h"
#include "track/tracked_frame.h"
#include "train/tracker_options.h"

#include <opencv2/core.hpp>

namespace face {

// rest_depth: tz of the state the stream was trained at, the scale the
// depth limits are relative to.
LossReason assess_frame(const TrackedFrame& frame, const TrackerOptions& options, const Camera& camera,
                        cv::Size frame_size, float rest_depth);

}  // namespace face
