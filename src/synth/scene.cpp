#include "synth/scene.h"

#include "geometry/pose.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>

namespace face::synth {

float FaceView::visible_fraction() const {
  if (unclipped_pixels <= 0) return 0.0f;
  return std::min(1.0f, static_cast<float>(visible_pixels) / static_cast<float>(unclipped_pixels));
}

Scene::Scene(const CandideModel& model, std::span<const float> shape_units, cv::Mat texture, cv::Mat background,
             const Camera& camera)
    : model_(&model), camera_(camera), background_(std::move(background)) {
  add_person(shape_units, std::move(texture));
}

int Scene::add_person(std::span<const float> shape_units, cv::Mat texture) {
  people_.emplace_back(*model_, shape_units, std::move(texture), background_.size());
  return person_count() - 1;
}

State Scene::rest_state(float face_px, int person) const {
  State b = State::Zero();
  b[kTz] = camera_.focal_px * geometry(person).face_width() / face_px;
  b[kTy] = kFaceMiddleY;  // puts the face's middle at the centre
  const float centre_x = (static_cast<float>(background_.cols) - 1.0f) / 2.0f - camera_.cx;
  const float centre_y = (static_cast<float>(background_.rows) - 1.0f) / 2.0f - camera_.cy;
  b[kTx] = centre_x * b[kTz] / camera_.focal_px;
  b[kTy] += centre_y * b[kTz] / camera_.focal_px;
  return b;
}

Eigen::Vector2f facing_angles_deg(const Vec3& middle_in_camera) {
  // R = Rx(rx)·Ry(ry): R·ẑ = (sin ry, −sin rx·cos ry, cos rx·cos ry) = the unit line of sight.
  const Vec3 d = middle_in_camera.normalized();
  constexpr float kDegPerRad = 180.0f / std::numbers::pi_v<float>;
  return {std::atan2(-d.y(), d.z()) * kDegPerRad, std::asin(std::clamp(d.x(), -1.0f, 1.0f)) * kDegPerRad};
}

State Scene::facing_state(float face_px, const Eigen::Vector2f& middle_in_image, float depth_factor,
                          int person) const {
  State b = State::Zero();
  b[kTz] = depth_factor * camera_.focal_px * geometry(person).face_width() / face_px;
  const Vec3 middle((middle_in_image.x() - camera_.cx) * b[kTz] / camera_.focal_px,
                    (middle_in_image.y() - camera_.cy) * b[kTz] / camera_.focal_px, b[kTz]);
  const Eigen::Vector2f angles = facing_angles_deg(middle);
  b[kRx] = angles.x();
  b[kRy] = angles.y();
  // The translation that keeps the turned face's middle where it was asked.
  const Vec3 offset = rotation_from_degrees(b[kRx], b[kRy], 0.0f) * Vec3(0.0f, -kFaceMiddleY, 0.0f);
  b[kTx] = middle.x() - offset.x();
  b[kTy] = middle.y() - offset.y();
  b[kTz] = middle.z() - offset.z();
  return b;
}

void Scene::render(const State& b, cv::Mat& frame, cv::Mat* face_mask) {
  background_.copyTo(frame);
  PersonPixels pixels;
  people_.at(0).draw(b, camera_, frame, face_mask ? &pixels : nullptr);
  if (face_mask) *face_mask = pixels.face;
}

void Scene::render(std::span<const State> states, cv::Mat& frame, std::vector<FaceView>& views) {
  if (states.size() != people_.size())
    throw std::invalid_argument("the scene has " + std::to_string(people_.size()) + " people, given " +
                                std::to_string(states.size()) + " states");
  std::vector<int> order(people_.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return states[a][kTz] > states[b][kTz]; });

  background_.copyTo(frame);
  views.assign(people_.size(), FaceView{});
  for (size_t k = 0; k < order.size(); ++k) {
    const int p = order[k];
    PersonPixels pixels;
    people_[p].draw(states[p], camera_, frame, &pixels);
    for (size_t j = 0; j < k; ++j) views[order[j]].visible.setTo(0, pixels.drawn);  // hidden behind p
    views[p].visible = pixels.face;
    views[p].in_frame_pixels = cv::countNonZero(pixels.face);
    views[p].unclipped_pixels = people_[p].face_pixels_unclipped(states[p], camera_);
  }
  for (FaceView& view : views) view.visible_pixels = cv::countNonZero(view.visible);
}

}  // namespace face::synth
