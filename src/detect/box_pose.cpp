#include "detect/box_pose.h"

#include <stdexcept>

namespace face {
namespace {

Eigen::Vector2f box_centre(const cv::Rect& box) {
  // Pixel centres at integers: a box from x to x + w − 1 is centred at x + (w − 1) / 2.
  return {static_cast<float>(box.x) + 0.5f * static_cast<float>(box.width - 1),
          static_cast<float>(box.y) + 0.5f * static_cast<float>(box.height - 1)};
}

}  // namespace

Pose pose_from_box(const cv::Rect& box, const BoxFraming& framing, float face_width, const Camera& camera) {
  if (box.width <= 0 || box.height <= 0 || !(framing.width_ratio > 0.0f) || !(face_width > 0.0f))
    throw std::invalid_argument("pose_from_box needs a non-empty box and a positive framing and face width");
  const float width = static_cast<float>(box.width);
  Pose pose;
  pose.tz = camera.focal_px * face_width / (framing.width_ratio * width);
  const Eigen::Vector2f origin = box_centre(box) + Eigen::Vector2f(framing.centre_dx, framing.centre_dy) * width;
  pose.tx = (origin.x() - camera.cx) * pose.tz / camera.focal_px;
  pose.ty = (origin.y() - camera.cy) * pose.tz / camera.focal_px;
  return pose;
}

BoxFraming framing_of(const cv::Rect& box, const Pose& pose, float face_width, const Camera& camera) {
  const float width = static_cast<float>(box.width);
  const Eigen::Vector2f origin = camera.project({pose.tx, pose.ty, pose.tz});
  const Eigen::Vector2f offset = (origin - box_centre(box)) / width;
  return {camera.focal_px * face_width / pose.tz / width, offset.x(), offset.y()};
}

}  // namespace face
