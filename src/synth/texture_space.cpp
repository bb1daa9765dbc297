#include "synth/texture_space.h"

#include "synth/rasterize.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace face::synth {

TextureSpace TextureSpace::for_model(const CandideModel& model, int face_width_px, int margin) {
  float x_min = std::numeric_limits<float>::max(), x_max = -x_min, y_min = x_min, y_max = -x_min;
  for (const Vec3& p : model.vertices) {
    x_min = std::min(x_min, p.x());
    x_max = std::max(x_max, p.x());
    y_min = std::min(y_min, p.y());
    y_max = std::max(y_max, p.y());
  }
  TextureSpace space;
  space.scale = static_cast<float>(face_width_px) / (x_max - x_min);
  space.u0 = static_cast<float>(margin) - space.scale * x_min;
  space.v0 = static_cast<float>(margin) + space.scale * y_max;
  space.width = face_width_px + 2 * margin + 1;
  space.height = static_cast<int>(std::ceil(space.scale * (y_max - y_min))) + 2 * margin + 1;
  return space;
}

std::vector<Eigen::Vector2f> texture_coords(const CandideModel& model, const TextureSpace& space) {
  std::vector<Eigen::Vector2f> uv;
  uv.reserve(model.vertices.size());
  for (const Vec3& p : model.vertices) uv.push_back(space.texel_of(p));
  return uv;
}

TexelOwners texel_owners(const CandideModel& model, const TextureSpace& space,
                         const std::vector<std::array<int, 3>>& outward_triangles) {
  TexelOwners owners{cv::Mat(space.height, space.width, CV_32S, cv::Scalar(-1)),
                     cv::Mat(space.height, space.width, CV_32FC3, cv::Scalar::all(0))};
  cv::Mat depth(space.height, space.width, CV_32F, cv::Scalar(-std::numeric_limits<float>::infinity()));
  const std::vector<Eigen::Vector2f> uv = texture_coords(model, space);
  for (int t = 0; t < static_cast<int>(outward_triangles.size()); ++t) {
    const auto& tri = outward_triangles[t];
    const Vec3 &a = model.vertices[tri[0]], &b = model.vertices[tri[1]], &c = model.vertices[tri[2]];
    if ((b - a).cross(c - a).z() <= 0.0f) continue;  // faces away from a frontal viewer
    rasterize_triangle(uv[tri[0]], uv[tri[1]], uv[tri[2]], space.width, space.height,
                       [&](int x, int y, float la, float lb, float lc) {
                         const float z = la * a.z() + lb * b.z() + lc * c.z();  // +z is towards the viewer
                         float& d = depth.at<float>(y, x);
                         if (z > d) {
                           d = z;
                           owners.triangle.at<int>(y, x) = t;
                           owners.barycentric.at<cv::Vec3f>(y, x) = cv::Vec3f(la, lb, lc);
                         }
                       });
  }
  return owners;
}

}  // namespace face::synth
