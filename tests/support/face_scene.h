#pragma once
// The one synthetic scene of the tests (tracker and backend tests): the
// procedurally textured Candide face (src/synth) over a blurred-noise
// background, at any frame size; and the vertex error between two states as
// a fraction of the face's on-screen width.

#include "geometry/camera.h"
#include "model/face_geometry.h"
#include "synth/face_renderer.h"

#include <opencv2/core.hpp>

#include <cstdint>
#include <memory>

namespace face::testing {

class FaceScene {
 public:
  FaceScene(cv::Size size, std::uint32_t seed);

  cv::Mat grey_at(const State& b) const;
  // Frontal, neutral, `face_px` pixels wide, centred on the principal point.
  State rest(float face_px) const;
  // Largest vertex distance in the image between `a` and `reference`, over
  // the on-screen width of the face at `reference`.
  double max_vertex_error(const State& a, const State& reference) const;

  const FaceGeometry& geometry() const { return geometry_; }
  const Camera& camera() const { return camera_; }
  cv::Size size() const { return background_.size(); }

 private:
  FaceGeometry geometry_;
  Camera camera_;
  std::shared_ptr<synth::FaceRenderer> renderer_;  // render() reuses scratch: not const
  cv::Mat background_;
};

}  // namespace face::testing
