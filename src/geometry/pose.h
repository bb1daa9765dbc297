#pragma once
// Head pose convention (docs/CONTRACT.md): a model point p goes to the camera as
// X = R·F·p + t with F = diag(1,-1,-1) (model +y up/+z out → camera y down/z
// forward, so a frontal upright face has R = I), R = Rx(rx)·Ry(ry)·Rz(rz),
// right-handed rotations in degrees, t in model units.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace face {

struct Pose {
  float rx = 0, ry = 0, rz = 0;  // degrees
  float tx = 0, ty = 0, tz = 0;  // model units, camera frame
};

Eigen::Matrix3f rotation_from_degrees(float rx, float ry, float rz);

// The rigid map X = R·F·p + t as one affine transform.
Eigen::Affine3f camera_from_model(const Pose& pose);

}  // namespace face
