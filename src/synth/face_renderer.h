#pragma once
// Draws the textured face mesh into a frame: z-buffered (nearest surface wins),
// back faces culled with the tracker's own test (outward normal · vertex < 0 in
// camera axes, as in sfi/patch_maps.cpp), and textured piecewise-affinely: a
// pixel's texel is the screen-space barycentric mix of its triangle's texture
// coordinates, sampled bilinearly. The tracker's warp is piecewise affine too,
// so warping a frame rendered at state b with b gives back the texture up to
// interpolation error.

#include "geometry/camera.h"
#include "model/candide_model.h"

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <array>
#include <span>
#include <vector>

namespace face::synth {

class FaceRenderer {
 public:
  // `triangles` outward-oriented (face::outward_triangles); `texture` CV_8UC3;
  // `texture_coords` one texel position per model vertex.
  FaceRenderer(std::vector<std::array<int, 3>> triangles, cv::Mat texture, std::vector<Eigen::Vector2f> texture_coords);

  // Draws over `frame` (CV_8UC3) and returns the number of pixels drawn. If
  // `triangle_of_pixel` is given it becomes a CV_32S map of the triangle seen
  // at each pixel (−1 where the face is not).
  int render(std::span<const Vec3> vertices_in_camera, const Camera& camera, cv::Mat& frame,
             cv::Mat* triangle_of_pixel = nullptr);

  const std::vector<std::array<int, 3>>& triangles() const { return triangles_; }
  const cv::Mat& texture() const { return texture_; }

 private:
  std::vector<std::array<int, 3>> triangles_;
  cv::Mat texture_;
  std::vector<Eigen::Vector2f> texture_coords_;
  // Per-frame scratch, kept to avoid reallocating.
  std::vector<Eigen::Vector2f> vertices_in_image_;
  cv::Mat inverse_depth_, triangle_of_pixel_;
};

// Bilinear lookup in a CV_8UC3 image (at least 2×2) at (u, v), texel centres
// at integers, clamped at the border. Returns B, G, R as floats.
Eigen::Vector3f sample_bilinear(const cv::Mat& bgr, float u, float v);

}  // namespace face::synth
