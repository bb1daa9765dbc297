#include "synth/overlay.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

namespace face::synth {
namespace {

constexpr int kShift = 4;  // sub-pixel bits for OpenCV's drawing

cv::Point subpixel(const Eigen::Vector2f& p) {
  // OpenCV draws with integer pixel centres too, so no offset is needed.
  return {static_cast<int>(std::lround(p.x() * (1 << kShift))), static_cast<int>(std::lround(p.y() * (1 << kShift)))};
}

}  // namespace

void draw_mesh_overlay(cv::Mat& bgr, const std::vector<Eigen::Vector2f>& vertices_in_image,
                       const std::vector<std::array<int, 3>>& triangles, cv::Scalar colour, int thickness,
                       int vertex_radius) {
  const int n = static_cast<int>(vertices_in_image.size());
  // Generous bounds: a vertex far outside the frame would only slow OpenCV down.
  const float margin = static_cast<float>(std::max(bgr.cols, bgr.rows));
  auto usable = [&](int v) {
    if (v < 0 || v >= n) return false;
    const Eigen::Vector2f& p = vertices_in_image[v];
    return p.allFinite() && p.x() > -margin && p.y() > -margin && p.x() < static_cast<float>(bgr.cols) + margin &&
           p.y() < static_cast<float>(bgr.rows) + margin;
  };
  std::set<std::pair<int, int>> drawn;
  for (const auto& t : triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = std::min(t[k], t[(k + 1) % 3]), b = std::max(t[k], t[(k + 1) % 3]);
      if (!usable(a) || !usable(b) || !drawn.emplace(a, b).second) continue;
      cv::line(bgr, subpixel(vertices_in_image[a]), subpixel(vertices_in_image[b]), colour, thickness, cv::LINE_AA,
               kShift);
    }
  if (vertex_radius > 0)
    for (int v = 0; v < n; ++v)
      if (usable(v))
        cv::circle(bgr, subpixel(vertices_in_image[v]), vertex_radius << kShift, colour, cv::FILLED, cv::LINE_AA,
                   kShift);
}

void draw_tracked_mesh(cv::Mat& bgr, const TrackRow& row, const std::vector<std::array<int, 3>>& triangles) {
  draw_mesh_overlay(bgr, row.vertices_in_image, triangles, row.success ? cv::Scalar(80, 255, 80) : cv::Scalar(60, 60, 255));
}

}  // namespace face::synth
