#pragma once
// A frontal, upright Candide pose from a face box alone (the Haar cascade
// gives no landmarks). The framing says how a detector's box sits on the face;
// it is measured, not guessed: tests/detect/box_pose_test.cpp renders the
// synthetic face (src/synth) at several sizes and places and checks these
// numbers against what the detector does.

#include "geometry/camera.h"
#include "geometry/pose.h"

#include <opencv2/core.hpp>

namespace face {

struct BoxFraming {
  // On-screen width of the neutral frontal face (focal · FaceGeometry::face_width / tz)
  // over the box's width.
  float width_ratio;
  // Where the model origin (t) projects, from the box's centre, in box widths (+x right, +y down).
  float centre_dx, centre_dy;
};

// OpenCV's haarcascade_frontalface_default.xml, measured on the synthetic face
// (27 frontal frames: 3 textures, 100/130/160 px wide, shifted ±0.3 face widths):
// width_ratio 0.859 (0.76 .. 1.01: the box's size jitters by ±15%), centre
// offset (0.007, 0.009) box widths (within ±0.03, dy up to 0.055). So the box
// is a square a little wider than Candide's face (which ends at the cheeks),
// centred on the model origin (between the eyes and the mouth).
inline constexpr BoxFraming kHaarFraming{0.86f, 0.0f, 0.01f};

// Frontal pose (rx = ry = rz = 0) that puts a face `face_width` model units
// wide into `box` as `framing` says.
Pose pose_from_box(const cv::Rect& box, const BoxFraming& framing, float face_width, const Camera& camera);

// What `framing` would have to be for `pose` (frontal) to be framed by `box`:
// the inverse of pose_from_box, used to measure a detector's framing.
BoxFraming framing_of(const cv::Rect& box, const Pose& pose, float face_width, const Camera& camera);

}  // namespace face
