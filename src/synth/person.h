#pragma once
// One synthetic person of a scene: a head silhouette (hair, neck) and the
// mouth's interior behind the textured Candide face, drawn over whatever the
// frame holds. Geometry is exactly the contract's: FaceGeometry with the
// person's shape units, then Camera::project.

#include "geometry/camera.h"
#include "model/candide_model.h"
#include "model/face_geometry.h"
#include "model/face_state.h"
#include "synth/face_renderer.h"

#include <opencv2/core.hpp>

#include <span>
#include <vector>

namespace face::synth {

// Model y of the face's middle (between the hairline and the chin): the point
// a scene puts where it wants the face (Scene::rest_state, placement).
inline constexpr float kFaceMiddleY = 0.1f;

// What one person's drawing covered in a frame.
struct PersonPixels {
  cv::Mat face;   // CV_8U, 255 where the face mesh was drawn
  cv::Mat drawn;  // CV_8U, non-zero wherever anything of the person (hair, neck, mouth, face) touched
};

class Person {
 public:
  // `texture` is in TextureSpace::for_model(model); `frame_size` sizes the
  // hair layer (its strands are fixed in the image).
  Person(const CandideModel& model, std::span<const float> shape_units, cv::Mat texture, cv::Size frame_size);

  const FaceGeometry& geometry() const { return geometry_; }
  const std::vector<float>& shape_units() const { return shape_units_; }
  const cv::Mat& texture() const { return renderer_.texture(); }

  // Draws the person at b over `frame` (CV_8UC3, the size given above). With
  // `pixels`, also says what it covered.
  void draw(const State& b, const Camera& camera, cv::Mat& frame, PersonPixels* pixels = nullptr);

  // The number of pixels the face mesh at b covers, as if the frame reached
  // as far as the mesh does (a face partly outside the frame counts whole).
  int face_pixels_unclipped(const State& b, const Camera& camera);

 private:
  void draw_head(const State& b, const Camera& camera, cv::Mat& frame, cv::Mat* drawn) const;
  void draw_mouth_interior(const State& b, const Camera& camera, cv::Mat& frame, cv::Mat* drawn) const;

  std::vector<float> shape_units_;
  FaceGeometry geometry_;
  FaceRenderer renderer_;
  FaceRenderer coverage_renderer_;  // the same mesh and texture, for off-frame counts (own scratch buffers)
  cv::Mat hair_;                    // the hair layer over the whole frame, already textured
  cv::Scalar skin_;
  std::vector<Vec3> vertices_in_camera_;
  cv::Mat triangle_of_pixel_, coverage_canvas_;
};

}  // namespace face::synth
