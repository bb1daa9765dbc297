#include "synth/person.h"

#include "geometry/pose.h"
#include "model/mesh_orientation.h"
#include "synth/face_texture.h"
#include "synth/noise.h"
#include "synth/texture_space.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace face::synth {
namespace {

// Candide-3 vertices of the upper lip's inner edge (corner to corner), and of
// the lips' outer contour: everything inside it that the mesh leaves open (the
// mouth when the jaw drops, the slits at the corners) shows the mouth's inside.
constexpr std::array<int, 5> kUpperInnerLip{88, 81, 87, 82, 89};
constexpr std::array<int, 3> kLowerInnerLip{84, 40, 83};  // right to left, closing the loop
constexpr std::array<int, 10> kOuterLips{88, 79, 33, 7, 66, 80, 89, 86, 8, 85};

std::vector<cv::Point> projected(const std::vector<Vec3>& points_in_model, const State& b, const Camera& camera) {
  const Eigen::Affine3f camera_from_face = camera_from_model(pose_of(b));
  std::vector<cv::Point> out;
  for (const Vec3& p : points_in_model) {
    const Vec3 q = camera_from_face * p;
    if (q.z() <= 0.0f) return {};
    const Eigen::Vector2f u = camera.project(q);
    out.emplace_back(static_cast<int>(std::lround(u.x() * 16.0f)), static_cast<int>(std::lround(u.y() * 16.0f)));
  }
  return out;
}

void fill(cv::Mat& image, const std::vector<cv::Point>& polygon, const cv::Scalar& colour) {
  if (polygon.size() < 3) return;
  std::vector<cv::Point> hull;
  cv::convexHull(polygon, hull);
  cv::fillConvexPoly(image, hull, colour, cv::LINE_AA, 4);
}

}  // namespace

Person::Person(const CandideModel& model, std::span<const float> shape_units, cv::Mat texture, cv::Size frame_size)
    : shape_units_(shape_units.begin(), shape_units.end()),
      geometry_(model, shape_units),
      renderer_(outward_triangles(model), texture, texture_coords(model, TextureSpace::for_model(model))),
      coverage_renderer_(renderer_.triangles(), texture, texture_coords(model, TextureSpace::for_model(model))) {
  // Colours for the head round the mask, taken from the texture itself so
  // that a photo texture gets matching hair and neck.
  const TextureSpace space = TextureSpace::for_model(model);
  const auto patch = [&](float x, float y) {
    const Eigen::Vector2f t = space.texel_of(x, y);
    const cv::Rect r(static_cast<int>(t.x()) - 4, static_cast<int>(t.y()) - 4, 9, 9);
    return cv::mean(texture(r & cv::Rect(0, 0, texture.cols, texture.rows)));
  };
  skin_ = patch(0.3f, -0.15f) * 0.7;  // the neck, in the chin's shadow
  const cv::Scalar hair = patch(0.0f, 1.0f);
  cv::RNG rng(0x4a1eULL);
  const cv::Mat strands = fractal_noise(frame_size, 6.0f, 3, rng);
  hair_.create(frame_size, CV_8UC3);
  for (int y = 0; y < hair_.rows; ++y)
    for (int x = 0; x < hair_.cols; ++x) {
      const float shade = 1.0f + 0.25f * strands.at<float>(y, x);
      for (int c = 0; c < 3; ++c) hair_.at<cv::Vec3b>(y, x)[c] = cv::saturate_cast<uchar>(hair[c] * shade);
    }
}

void Person::draw_head(const State& b, const Camera& camera, cv::Mat& frame, cv::Mat* drawn) const {
  // Silhouettes of an ellipsoid skull (hair) and a neck cylinder, behind the mask.
  std::vector<Vec3> skull, neck;
  for (int i = 0; i <= 12; ++i)
    for (int j = 0; j < 24; ++j) {
      const float theta = std::numbers::pi_v<float> * static_cast<float>(i) / 12.0f;
      const float phi = 2.0f * std::numbers::pi_v<float> * static_cast<float>(j) / 24.0f;
      skull.emplace_back(0.72f * std::sin(theta) * std::cos(phi), 0.35f + 0.85f * std::cos(theta),
                         -0.45f + 0.7f * std::sin(theta) * std::sin(phi));
    }
  for (int j = 0; j < 24; ++j) {
    const float phi = 2.0f * std::numbers::pi_v<float> * static_cast<float>(j) / 24.0f;
    for (float y : {-0.45f, -2.0f}) neck.emplace_back(0.42f * std::cos(phi), y, -0.4f + 0.32f * std::sin(phi));
  }
  const std::vector<cv::Point> neck_outline = projected(neck, b, camera);
  fill(frame, neck_outline, skin_);
  cv::Mat mask(frame.size(), CV_8U, cv::Scalar(0));
  fill(mask, projected(skull, b, camera), cv::Scalar(255));
  hair_.copyTo(frame, mask);
  if (drawn) {
    fill(*drawn, neck_outline, cv::Scalar(255));
    *drawn |= mask;
  }
}

void Person::draw_mouth_interior(const State& b, const Camera& camera, cv::Mat& frame, cv::Mat* drawn) const {
  std::vector<Vec3> model;
  geometry_.vertices_in_model(b, model);
  std::vector<Vec3> opening, inner, teeth;
  for (int v : kOuterLips) opening.push_back(model[v]);
  for (int v : kUpperInnerLip) inner.push_back(model[v]);
  for (int v : kLowerInnerLip) inner.push_back(model[v]);
  // Upper teeth hang from the upper lip, stopping short of the corners.
  const std::vector<Vec3> gum{0.5f * (model[88] + model[81]), model[81], model[87], model[82],
                              0.5f * (model[82] + model[89])};
  for (const Vec3& p : gum) teeth.push_back(p - Vec3(0.0f, 0.0f, 0.01f));
  for (auto it = gum.rbegin(); it != gum.rend(); ++it) teeth.push_back(*it - Vec3(0.0f, 0.04f, 0.02f));
  const std::vector<cv::Point> mouth = projected(opening, b, camera), gap = projected(inner, b, camera),
                               upper_teeth = projected(teeth, b, camera);
  if (mouth.empty() || gap.empty() || upper_teeth.empty()) return;  // behind the camera
  cv::Mat mouth_mask(frame.size(), CV_8U, cv::Scalar(0)), gap_mask = mouth_mask.clone(),
                                                          teeth_mask = mouth_mask.clone();
  const auto polygon = [](cv::Mat& mask, const std::vector<cv::Point>& points) {
    cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{points}, cv::Scalar(255), cv::LINE_8, 4);
  };
  polygon(mouth_mask, mouth);
  polygon(gap_mask, gap);
  polygon(teeth_mask, upper_teeth);
  frame.setTo(kMouthInterior, mouth_mask);
  frame.setTo(cv::Scalar(200, 212, 222), gap_mask & teeth_mask);  // teeth only between the lips
  if (drawn) *drawn |= mouth_mask;  // the gap and the teeth lie inside it
}

void Person::draw(const State& b, const Camera& camera, cv::Mat& frame, PersonPixels* pixels) {
  cv::Mat* drawn = nullptr;
  if (pixels) {
    pixels->drawn = cv::Mat::zeros(frame.size(), CV_8U);
    drawn = &pixels->drawn;
  }
  draw_head(b, camera, frame, drawn);
  draw_mouth_interior(b, camera, frame, drawn);
  geometry_.vertices_in_camera(b, vertices_in_camera_);
  renderer_.render(vertices_in_camera_, camera, frame, pixels ? &triangle_of_pixel_ : nullptr);
  if (pixels) {
    pixels->face = triangle_of_pixel_ >= 0;
    pixels->drawn |= pixels->face;
  }
}

int Person::face_pixels_unclipped(const State& b, const Camera& camera) {
  geometry_.vertices_in_camera(b, vertices_in_camera_);
  float lo_x = INFINITY, lo_y = INFINITY, hi_x = -INFINITY, hi_y = -INFINITY;
  for (const Vec3& p : vertices_in_camera_) {
    if (!(p.z() > 0.0f)) continue;  // the renderer leaves out triangles behind the camera
    const Eigen::Vector2f u = camera.project(p);
    lo_x = std::min(lo_x, u.x());
    lo_y = std::min(lo_y, u.y());
    hi_x = std::max(hi_x, u.x());
    hi_y = std::max(hi_y, u.y());
  }
  if (!(lo_x <= hi_x && lo_y <= hi_y)) return 0;
  // A canvas over the mesh's box, its pixel centres on the frame's (an integer shift).
  const int x0 = static_cast<int>(std::floor(lo_x)) - 1, y0 = static_cast<int>(std::floor(lo_y)) - 1;
  const cv::Size size(static_cast<int>(std::ceil(hi_x)) - x0 + 2, static_cast<int>(std::ceil(hi_y)) - y0 + 2);
  Camera shifted = camera;
  shifted.cx -= static_cast<float>(x0);
  shifted.cy -= static_cast<float>(y0);
  coverage_canvas_.create(size, CV_8UC3);
  return coverage_renderer_.render(vertices_in_camera_, shifted, coverage_canvas_);
}

}  // namespace face::synth
