#include "geometry/pose.h"

#include <numbers>

namespace face {

Eigen::Matrix3f rotation_from_degrees(float rx, float ry, float rz) {
  constexpr float kRadPerDeg = std::numbers::pi_v<float> / 180.0f;
  return (Eigen::AngleAxisf(rx * kRadPerDeg, Eigen::Vector3f::UnitX()) *
          Eigen::AngleAxisf(ry * kRadPerDeg, Eigen::Vector3f::UnitY()) *
          Eigen::AngleAxisf(rz * kRadPerDeg, Eigen::Vector3f::UnitZ()))
      .toRotationMatrix();
}

Eigen::Affine3f camera_from_model(const Pose& pose) {
  const Eigen::Matrix3f flip = Eigen::Vector3f(1.0f, -1.0f, -1.0f).asDiagonal();
  Eigen::Affine3f out = Eigen::Affine3f::Identity();
  out.linear() = rotation_from_degrees(pose.rx, pose.ry, pose.rz) * flip;
  out.translation() = Eigen::Vector3f(pose.tx, pose.ty, pose.tz);
  return out;
}

}  // namespace face
