#pragma once
// A person's face: the Candide model reshaped once by its shape units, then
// posed and animated per state b. The tracked animation units are kept dense so
// that evaluating a state costs 113 × 9 multiply-adds.

#include "geometry/camera.h"
#include "geometry/pose.h"
#include "model/candide_model.h"
#include "model/face_state.h"

#include <span>
#include <vector>

namespace face {

Pose pose_of(const State& b);

class FaceGeometry {
 public:
  // `shape_units` holds one value per shape unit of the model (missing ones are 0).
  FaceGeometry(const CandideModel& model, std::span<const float> shape_units);

  const CandideModel& model() const { return *model_; }
  int vertex_count() const { return static_cast<int>(person_neutral_.size()); }
  // Width of the person's neutral face along model x (its extreme vertices).
  float face_width() const { return face_width_; }

  // The person's neutral mesh and each tracked unit's dense displacements
  // (model frame): what a device needs to pose the mesh itself.
  const std::vector<Vec3>& neutral_vertices() const { return person_neutral_; }
  const std::vector<Vec3>& animation_delta(int unit) const { return animation_delta_.at(unit); }

  // Deformed by the state's animation units; model frame, no pose.
  void vertices_in_model(const State& b, std::vector<Vec3>& out) const;
  void vertices_in_camera(const State& b, std::vector<Vec3>& out) const;
  void vertices_in_image(const State& b, const Camera& camera,
                         std::vector<Eigen::Vector2f>& out) const;

 private:
  const CandideModel* model_;
  std::vector<Vec3> person_neutral_;
  // animation_delta_[k][v]: displacement of vertex v per unit of tracked unit k.
  std::array<std::vector<Vec3>, kAnimationSize> animation_delta_;
  float face_width_ = 0.0f;
};

}  // namespace face
