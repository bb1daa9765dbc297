#pragma once
// Synthetic views: the background, then one or more people (synth/person.h:
// head silhouette, mouth interior and textured Candide face), each at its own
// state. Several people are drawn back to front by depth, so that a nearer
// person hides a farther one. Geometry is exactly the contract's:
// FaceGeometry::vertices_in_camera + Camera::project.

#include "geometry/camera.h"
#include "model/candide_model.h"
#include "model/face_geometry.h"
#include "model/face_state.h"
#include "synth/person.h"

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <span>
#include <vector>

namespace face::synth {

// One person's face in a frame with several people.
struct FaceView {
  cv::Mat visible;           // CV_8U, 255 where its face mesh is seen (not hidden by a nearer person)
  int visible_pixels = 0;    // the pixels of `visible`
  int in_frame_pixels = 0;   // its face mesh's pixels inside the frame, hidden or not
  int unclipped_pixels = 0;  // its face mesh's pixels as if the frame had no edges
  bool in_frame() const { return in_frame_pixels > 0; }
  // Of all its own pixels, the share seen: neither hidden by another person nor outside the frame.
  float visible_fraction() const;
};

class Scene {
 public:
  // Person 0 has `shape_units` and `texture` (in TextureSpace::for_model(model),
  // texture_space.h); `background` fixes the frame size.
  Scene(const CandideModel& model, std::span<const float> shape_units, cv::Mat texture, cv::Mat background,
        const Camera& camera);

  // Adds a person; returns its index.
  int add_person(std::span<const float> shape_units, cv::Mat texture);

  const Camera& camera() const { return camera_; }
  int person_count() const { return static_cast<int>(people_.size()); }
  const Person& person(int index) const { return people_.at(index); }
  const FaceGeometry& geometry(int person = 0) const { return people_.at(person).geometry(); }
  cv::Size frame_size() const { return background_.size(); }
  const cv::Mat& background() const { return background_; }

  // Frontal, neutral, the face `face_px` pixels wide and centred in the frame.
  State rest_state(float face_px, int person = 0) const;
  // Neutral, the face's middle (model y = kFaceMiddleY) at `middle_in_image`,
  // `depth_factor` times as far as rest_state's depth, turned to face the camera.
  State facing_state(float face_px, const Eigen::Vector2f& middle_in_image, float depth_factor, int person = 0) const;

  // Person 0 alone at b (CV_8UC3). `face_mask` (CV_8U, 255 on the face) if given.
  void render(const State& b, cv::Mat& frame, cv::Mat* face_mask = nullptr);

  // Every person, person k at states[k], the farthest (largest tz) first;
  // `views[k]` says what of person k's face is seen.
  void render(std::span<const State> states, cv::Mat& frame, std::vector<FaceView>& views);

 private:
  const CandideModel* model_;
  Camera camera_;
  cv::Mat background_;
  std::vector<Person> people_;
};

// The pose angles (rx, ry in degrees) that turn a face whose middle is at
// `middle_in_camera` to look straight at the camera (R·ẑ along the line of sight).
Eigen::Vector2f facing_angles_deg(const Vec3& middle_in_camera);

}  // namespace face::synth
