#pragma once
// How far a tracked state is from the truth, the way cca-eval scores tracks:
// the mean distance between the two projected meshes over the true face's
// width on screen.

#include "geometry/camera.h"
#include "model/face_geometry.h"

#include <algorithm>
#include <vector>

namespace face::testing {

inline double vertex_error(const FaceGeometry& geometry, const Camera& camera, const State& tracked,
                           const State& truth) {
  std::vector<Eigen::Vector2f> pa, pb;
  geometry.vertices_in_image(tracked, camera, pa);
  geometry.vertices_in_image(truth, camera, pb);
  float lo = pb[0].x(), hi = pb[0].x();
  double sum = 0;
  for (size_t v = 0; v < pa.size(); ++v) {
    sum += (pa[v] - pb[v]).norm();
    lo = std::min(lo, pb[v].x());
    hi = std::max(hi, pb[v].x());
  }
  return sum / static_cast<double>(pa.size()) / (hi - lo);
}

}  // namespace face::testing
