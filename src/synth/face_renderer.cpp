#include "synth/face_renderer.h"

#include "synth/rasterize.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace face::synth {

FaceRenderer::FaceRenderer(std::vector<std::array<int, 3>> triangles, cv::Mat texture,
                           std::vector<Eigen::Vector2f> texture_coords)
    : triangles_(std::move(triangles)), texture_(std::move(texture)), texture_coords_(std::move(texture_coords)) {
  if (texture_.type() != CV_8UC3 || texture_.cols < 2 || texture_.rows < 2)
    throw std::invalid_argument("the face texture must be 8-bit BGR, at least 2×2");
  for (const auto& t : triangles_)
    for (int v : t)
      if (v < 0 || v >= static_cast<int>(texture_coords_.size()))
        throw std::invalid_argument("a triangle refers to vertex " + std::to_string(v) +
                                    ", which has no texture coordinates");
}

Eigen::Vector3f sample_bilinear(const cv::Mat& bgr, float u, float v) {
  const float max_u = static_cast<float>(bgr.cols - 1), max_v = static_cast<float>(bgr.rows - 1);
  u = std::clamp(u, 0.0f, max_u);
  v = std::clamp(v, 0.0f, max_v);
  // As in sfi/warp.cpp: the base stays one texel inside so the far weights are 0 at the border.
  const int u0 = std::min(static_cast<int>(u), bgr.cols - 2), v0 = std::min(static_cast<int>(v), bgr.rows - 2);
  const int u1 = u0 + 1, v1 = v0 + 1;
  const float fu = u - static_cast<float>(u0), fv = v - static_cast<float>(v0);
  const auto* top = bgr.ptr<cv::Vec3b>(v0);
  const auto* bottom = bgr.ptr<cv::Vec3b>(v1);
  Eigen::Vector3f out;
  for (int c = 0; c < 3; ++c) {
    const float t = static_cast<float>(top[u0][c]) + fu * static_cast<float>(top[u1][c] - top[u0][c]);
    const float b = static_cast<float>(bottom[u0][c]) + fu * static_cast<float>(bottom[u1][c] - bottom[u0][c]);
    out[c] = t + fv * (b - t);
  }
  return out;
}

int FaceRenderer::render(std::span<const Vec3> vertices_in_camera, const Camera& camera, cv::Mat& frame,
                         cv::Mat* triangle_of_pixel) {
  if (frame.type() != CV_8UC3 || frame.empty()) throw std::invalid_argument("the render target must be 8-bit BGR");
  if (vertices_in_camera.size() != texture_coords_.size())
    throw std::invalid_argument("the mesh has " + std::to_string(vertices_in_camera.size()) +
                                " vertices, the texture coordinates " + std::to_string(texture_coords_.size()));
  vertices_in_image_.resize(vertices_in_camera.size());
  for (size_t v = 0; v < vertices_in_camera.size(); ++v) vertices_in_image_[v] = camera.project(vertices_in_camera[v]);
  inverse_depth_.create(frame.size(), CV_32F);
  inverse_depth_.setTo(0.0f);  // 1/Z of the background: infinitely far
  triangle_of_pixel_.create(frame.size(), CV_32S);
  triangle_of_pixel_.setTo(-1);

  int drawn = 0;
  for (int t = 0; t < static_cast<int>(triangles_.size()); ++t) {
    const auto& tri = triangles_[t];
    const Vec3 &a = vertices_in_camera[tri[0]], &b = vertices_in_camera[tri[1]], &c = vertices_in_camera[tri[2]];
    if (!(a.z() > 0.0f && b.z() > 0.0f && c.z() > 0.0f)) continue;
    if (!((b - a).cross(c - a).dot(a) < 0.0f)) continue;  // back face (or degenerate)
    const float inv_a = 1.0f / a.z(), inv_b = 1.0f / b.z(), inv_c = 1.0f / c.z();
    const Eigen::Vector2f &ta = texture_coords_[tri[0]], &tb = texture_coords_[tri[1]], &tc = texture_coords_[tri[2]];
    rasterize_triangle(vertices_in_image_[tri[0]], vertices_in_image_[tri[1]], vertices_in_image_[tri[2]], frame.cols,
                       frame.rows, [&](int x, int y, float la, float lb, float lc) {
                         // 1/Z is affine in screen space for a planar triangle.
                         const float inverse_z = la * inv_a + lb * inv_b + lc * inv_c;
                         float& nearest = inverse_depth_.at<float>(y, x);
                         if (!(inverse_z > nearest)) return;
                         nearest = inverse_z;
                         int& seen = triangle_of_pixel_.at<int>(y, x);
                         if (seen < 0) ++drawn;
                         seen = t;
                         const Eigen::Vector2f uv = la * ta + lb * tb + lc * tc;
                         const Eigen::Vector3f colour = sample_bilinear(texture_, uv.x(), uv.y());
                         cv::Vec3b& pixel = frame.at<cv::Vec3b>(y, x);
                         for (int k = 0; k < 3; ++k)
                           pixel[k] = static_cast<unsigned char>(std::lround(std::clamp(colour[k], 0.0f, 255.0f)));
                       });
  }
  if (triangle_of_pixel) triangle_of_pixel_.copyTo(*triangle_of_pixel);
  return drawn;
}

}  // namespace face::synth
