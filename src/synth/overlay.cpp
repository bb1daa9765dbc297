#include "synth/overlay.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <array>
#include <set>
#include <string>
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

cv::Scalar face_colour(int id) {
  // BGR: green, light blue, yellow, magenta, white, cyan; none near the red of a lost face.
  static const std::array<cv::Scalar, 6> colours{kTruthColour,           cv::Scalar(255, 200, 60),
                                                 cv::Scalar(60, 230, 255), cv::Scalar(255, 90, 255),
                                                 cv::Scalar(235, 235, 235), cv::Scalar(230, 230, 40)};
  return colours[static_cast<size_t>(std::abs(id)) % colours.size()];
}

void draw_face_id(cv::Mat& bgr, const std::vector<Eigen::Vector2f>& vertices_in_image, int id, cv::Scalar colour) {
  if (vertices_in_image.empty()) return;
  Eigen::Vector2f lo = vertices_in_image[0], hi = lo;
  for (const auto& v : vertices_in_image) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const std::string text = std::to_string(id);
  constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
  constexpr double kScale = 0.7;
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, kFont, kScale, 2, &baseline);
  // Centred over the box, kept inside the frame so an id stays readable at the edges.
  const int x = std::clamp(static_cast<int>(std::lround(0.5f * (lo.x() + hi.x()))) - size.width / 2, 0,
                           std::max(0, bgr.cols - size.width));
  const int y = std::clamp(static_cast<int>(std::lround(lo.y())) - 6, size.height, std::max(size.height, bgr.rows - 2));
  cv::putText(bgr, text, cv::Point(x, y), kFont, kScale, cv::Scalar(0, 0, 0), 4, cv::LINE_AA);
  cv::putText(bgr, text, cv::Point(x, y), kFont, kScale, colour, 2, cv::LINE_AA);
}

void draw_tracked_mesh(cv::Mat& bgr, const TrackRow& row, const std::vector<std::array<int, 3>>& triangles,
                       bool by_face_id) {
  const cv::Scalar tracked = by_face_id ? face_colour(row.face_id) : kTruthColour;
  draw_mesh_overlay(bgr, row.vertices_in_image, triangles, row.success ? tracked : cv::Scalar(60, 60, 255));
}

}  // namespace face::synth
