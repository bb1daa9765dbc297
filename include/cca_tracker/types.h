#pragma once
// What the tracker reports, and the image types it reads. Conventions are
// those of CONTRACT.md: Candide model axes (+x the face's own left, +y up, +z
// out of the face), OpenCV camera axes (x right, y down, z forward), pixel
// centres at integer coordinates, R = Rx(rx)·Ry(ry)·Rz(rz) in degrees,
// translation in model units (the face is about 1.2 units wide).

#include "cca_tracker/export.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace cca_tracker {

// Every failure of the library: a missing or malformed model, INIT.json or
// video, no face found, no Vulkan device when one was asked for, a frame of
// the wrong size or type. what() is one line saying what and where.
class CCA_TRACKER_API Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr int kPoseSize = 6;       // rx ry rz tx ty tz
inline constexpr int kAnimationSize = 9;  // the tracked animation units

// "pose_Rx", ..., "pose_Tz": TRACK.csv's column names for FrameResult::pose.
CCA_TRACKER_API const std::array<std::string_view, kPoseSize>& pose_names();
// "upper_lip_raiser", "jaw_drop", ..., "yaw_right_eyeball": the contract's
// order, that of FrameResult::animation and of TRACK.csv's columns.
CCA_TRACKER_API const std::array<std::string_view, kAnimationSize>& animation_unit_names();

// A point in the image, in pixels.
struct Point2 {
  float x = 0, y = 0;
};

// Why a frame was marked lost (success false).
enum class LossReason { kNone, kNumeric, kImplausiblePose, kOutOfFrame, kResidual };
// "none", "non-finite state", "implausible pose", "face outside the frame",
// "appearance does not match".
CCA_TRACKER_API std::string_view to_string(LossReason reason);

// The tracker's answer for one frame of one stream.
struct FrameResult {
  int frame = 0;  // index in its stream; 0 is the frame the stream was started (trained) on
  int face_id = 0;  // which face of its video (track_video with several faces); 0 for a Tracker's streams
  bool success = true;
  float confidence = 1;  // in [0, 1]: 1 − normalized appearance residual / √2, halved when lost
  LossReason loss = LossReason::kNone;  // why success is false
  // rx ry rz in degrees, tx ty tz in model units (camera from model, see above).
  std::array<float, kPoseSize> pose{};
  // The 9 animation units, in animation_unit_names() order (Candide's own unit multipliers).
  std::array<float, kAnimationSize> animation{};
  // Every model vertex (113 for Candide-3, in its file order) in the image.
  std::vector<Point2> vertices;
  bool relocated = false;  // the frame started from a face found again by the detector
  bool retrained = false;  // the tracker was trained again on this frame
};

// An 8-bit grey image in memory the caller owns (read during the call only).
struct GreyImage {
  const std::uint8_t* data = nullptr;
  int width = 0, height = 0;
  std::ptrdiff_t stride = 0;  // bytes from one row to the next (at least width); 0: width
};

}  // namespace cca_tracker
