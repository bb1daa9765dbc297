#pragma once
// One synthetic view: the background, a head silhouette (hair, neck) and the
// mouth's interior behind the textured Candide face, at a state b. Geometry is
// exactly the contract's: FaceGeometry::vertices_in_camera + Camera::project.

#include "geometry/camera.h"
#include "model/candide_model.h"
#include "model/face_geometry.h"
#include "model/face_state.h"
#include "synth/face_renderer.h"

#include <opencv2/core.hpp>

#include <span>
#include <vector>

namespace face::synth {

class Scene {
 public:
  // `texture` is in TextureSpace::for_model(model) (texture_space.h);
  // `background` fixes the frame size.
  Scene(const CandideModel& model, std::span<const float> shape_units, cv::Mat texture, cv::Mat background,
        const Camera& camera);

  const Camera& camera() const { return camera_; }
  const FaceGeometry& geometry() const { return geometry_; }
  cv::Size frame_size() const { return background_.size(); }

  // Frontal, neutral, the face `face_px` pixels wide and centred in the frame.
  State rest_state(float face_px) const;

  // The clean frame at b (CV_8UC3). `face_mask` (CV_8U, 255 on the face) if given.
  void render(const State& b, cv::Mat& frame, cv::Mat* face_mask = nullptr);

 private:
  void draw_head(const State& b, cv::Mat& frame) const;
  void draw_mouth_interior(const State& b, cv::Mat& frame) const;

  FaceGeometry geometry_;
  Camera camera_;
  FaceRenderer renderer_;
  cv::Mat background_, hair_;  // hair_: the backdrop's hair layer, already textured
  cv::Scalar skin_;
  std::vector<Vec3> vertices_in_camera_;
  cv::Mat triangle_of_pixel_;
};

}  // namespace face::synth
