#include "synthetic_faces.h"

#include "../src/test_data.h"
#include "model/face_geometry.h"
#include "synth/background.h"
#include "synth/face_texture.h"
#include "synth/texture_space.h"

#include <algorithm>
#include <cmath>

namespace face::testing {

SyntheticFaces::SyntheticFaces(std::uint32_t seed, cv::Size size)
    : scene_(candide(), std::vector<float>(candide().shape_units.size(), 0.0f),
             synth::procedural_face_texture(candide(), synth::TextureSpace::for_model(candide()), seed),
             synth::procedural_background(size, seed), Camera::default_for(size.width, size.height)) {}

State SyntheticFaces::state(float face_px, float rx, float ry, float rz, float shift_x_faces) const {
  State b = scene_.rest_state(face_px);
  b[kRx] = rx;
  b[kRy] = ry;
  b[kRz] = rz;
  b[kTx] += shift_x_faces * scene_.geometry().face_width();
  return b;
}

cv::Mat SyntheticFaces::render(const State& b) {
  cv::Mat frame;
  scene_.render(b, frame);
  return frame;
}

std::vector<Eigen::Vector2f> SyntheticFaces::vertices(const State& b) const {
  std::vector<Eigen::Vector2f> out;
  scene_.geometry().vertices_in_image(b, scene_.camera(), out);
  return out;
}

std::vector<Eigen::Vector2f> mesh_of(const InitialFace& face) {
  std::vector<Eigen::Vector2f> mesh;
  FaceGeometry(candide(), face.shape_units).vertices_in_image(face.state, face.camera, mesh);
  return mesh;
}

MeshError mesh_error(const std::vector<Eigen::Vector2f>& mesh, const std::vector<Eigen::Vector2f>& truth) {
  float lo = truth.at(0).x(), hi = lo;
  for (const auto& p : truth) {
    lo = std::min(lo, p.x());
    hi = std::max(hi, p.x());
  }
  double sum = 0, worst = 0;
  for (size_t v = 0; v < truth.size(); ++v) {
    const double d = (mesh.at(v) - truth[v]).norm();
    sum += d * d;
    worst = std::max(worst, d);
  }
  const double width = hi - lo;
  return {std::sqrt(sum / double(truth.size())) / width, worst / width};
}

}  // namespace face::testing
