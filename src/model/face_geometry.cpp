#include "model/face_geometry.h"

#include <algorithm>
#include <stdexcept>

namespace face {

Pose pose_of(const State& b) {
  return {b[kRx], b[kRy], b[kRz], b[kTx], b[kTy], b[kTz]};
}

FaceGeometry::FaceGeometry(const CandideModel& model, std::span<const float> shape_units)
    : model_(&model), person_neutral_(model.deformed(shape_units, {}, {})) {
  for (int k = 0; k < kAnimationSize; ++k) {
    const int unit = kTrackedUnits[k].unit_index;
    if (unit >= static_cast<int>(model.animation_units.size()))
      throw std::invalid_argument("the model has " + std::to_string(model.animation_units.size()) +
                                  " animation units; the tracker needs unit " + std::to_string(unit) +
                                  " (" + std::string(kTrackedUnits[k].csv_name) + ")");
    auto& dense = animation_delta_[k];
    dense.assign(person_neutral_.size(), Vec3::Zero());
    const DeformationUnit& u = model.animation_units[unit];
    for (size_t i = 0; i < u.vertex.size(); ++i) dense[u.vertex[i]] += u.delta[i];
  }
  const auto [lo, hi] = std::minmax_element(person_neutral_.begin(), person_neutral_.end(),
                                            [](const Vec3& a, const Vec3& c) { return a.x() < c.x(); });
  face_width_ = hi->x() - lo->x();
}

void FaceGeometry::vertices_in_model(const State& b, std::vector<Vec3>& out) const {
  out = person_neutral_;
  for (int k = 0; k < kAnimationSize; ++k) {
    const float value = b[kPoseSize + k];
    if (value == 0.0f) continue;
    const auto& dense = animation_delta_[k];
    for (size_t v = 0; v < out.size(); ++v) out[v] += value * dense[v];
  }
}

void FaceGeometry::vertices_in_camera(const State& b, std::vector<Vec3>& out) const {
  vertices_in_model(b, out);
  const Eigen::Affine3f camera_from_face = camera_from_model(pose_of(b));
  for (auto& p : out) p = camera_from_face * p;
}

void FaceGeometry::vertices_in_image(const State& b, const Camera& camera,
                                     std::vector<Eigen::Vector2f>& out) const {
  std::vector<Vec3> in_camera;
  vertices_in_camera(b, in_camera);
  out.resize(in_camera.size());
  for (size_t v = 0; v < in_camera.size(); ++v) out[v] = camera.project(in_camera[v]);
}

}  // namespace face
