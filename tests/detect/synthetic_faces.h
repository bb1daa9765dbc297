#pragma once
// Frames for the detector tests: the synthetic face of src/synth (procedural
// texture, head silhouette, cluttered backdrop) at any state, with its true
// mesh, and how far another mesh lies from it as a fraction of the face width.

#include "geometry/camera.h"
#include "model/face_state.h"
#include "synth/scene.h"
#include "init/init_fit.h"

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <cstdint>
#include <vector>

namespace face::testing {

struct MeshError {
  double rms, max;  // vertex distances over the true mesh's on-screen width
};

class SyntheticFaces {
 public:
  explicit SyntheticFaces(std::uint32_t seed, cv::Size size = {360, 288});

  // Frontal, neutral, `face_px` wide, centred; then turned and shifted.
  State state(float face_px, float rx = 0, float ry = 0, float rz = 0, float shift_x_faces = 0) const;
  cv::Mat render(const State& b);  // BGR
  std::vector<Eigen::Vector2f> vertices(const State& b) const;
  const synth::Scene& scene() const { return scene_; }
  const Camera& camera() const { return scene_.camera(); }

 private:
  synth::Scene scene_;
};

// The mesh an initialization puts in the image (model: testing::candide()).
std::vector<Eigen::Vector2f> mesh_of(const InitialFace& face);

MeshError mesh_error(const std::vector<Eigen::Vector2f>& mesh, const std::vector<Eigen::Vector2f>& truth);

}  // namespace face::testing
