#pragma once
// How far a tracked state is from the truth, the way cca-eval scores tracks:
// the mean distance between the two projected meshes over the true face's
// width on screen.

#include "geometry/camera.h"
#include "model/face_geometry.h"

#include <algorithm>
#include <vector>

namespace face::testing {

// Mean distance between corresponding points over the x extent of `truth`.
inline double mean_point_error(const std::vector<Eigen::Vector2f>& points, const std::vector<Eigen::Vector2f>& truth) {
  float lo = truth[0].x(), hi = truth[0].x();
  double sum = 0;
  for (size_t v = 0; v < points.size(); ++v) {
    sum += (points[v] - truth[v]).norm();
    lo = std::min(lo, truth[v].x());
    hi = std::max(hi, truth[v].x());
  }
  return sum / static_cast<double>(points.size()) / (hi - lo);
}

inline double vertex_error(const FaceGeometry& geometry, const Camera& camera, const State& tracked,
                           const State& truth) {
  std::vector<Eigen::Vector2f> pa, pb;
  geometry.vertices_in_image(tracked, camera, pa);
  geometry.vertices_in_image(truth, camera, pb);
  return mean_point_error(pa, pb);
}

}  // namespace face::testing
