#pragma once
// Pinhole camera with OpenCV axes (x right, y down, z forward). Pixel centres
// are at integer coordinates: pixel (0,0) covers [-0.5, 0.5]².

#include <Eigen/Core>

namespace face {

struct Camera {
  float focal_px = 0.0f;  // focal length in pixels (square pixels, no skew)
  float cx = 0.0f, cy = 0.0f;  // principal point in pixels

  // The contract's default: focal = image width, principal point at the centre.
  static Camera default_for(int width, int height) {
    return {static_cast<float>(width), (static_cast<float>(width) - 1.0f) / 2.0f,
            (static_cast<float>(height) - 1.0f) / 2.0f};
  }

  Eigen::Vector2f project(const Eigen::Vector3f& point_in_camera) const {
    return {focal_px * point_in_camera.x() / point_in_camera.z() + cx,
            focal_px * point_in_camera.y() / point_in_camera.z() + cy};
  }
};

}  // namespace face
