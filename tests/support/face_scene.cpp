#include "face_scene.h"

#include "model/mesh_orientation.h"
#include "synth/face_texture.h"
#include "synth/texture_space.h"
#include "test_data.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>

namespace face::testing {

FaceScene::FaceScene(cv::Size size, std::uint32_t seed)
    : geometry_(candide(), {}), camera_(Camera::default_for(size.width, size.height)) {
  const auto space = synth::TextureSpace::for_model(candide());
  renderer_ = std::make_shared<synth::FaceRenderer>(outward_triangles(candide()),
                                                    synth::procedural_face_texture(candide(), space, seed),
                                                    synth::texture_coords(candide(), space));
  background_.create(size, CV_8UC3);
  cv::RNG rng(seed + 1);
  rng.fill(background_, cv::RNG::UNIFORM, 40, 200);
  cv::GaussianBlur(background_, background_, {0, 0}, 3.0);
}

cv::Mat FaceScene::grey_at(const State& b) const {
  cv::Mat frame = background_.clone();
  std::vector<Vec3> in_camera;
  geometry_.vertices_in_camera(b, in_camera);
  renderer_->render(in_camera, camera_, frame);
  cv::Mat grey;
  cv::cvtColor(frame, grey, cv::COLOR_BGR2GRAY);
  return grey;
}

State FaceScene::rest(float face_px) const {
  State b = State::Zero();
  b[kTz] = camera_.focal_px * geometry_.face_width() / face_px;
  return b;
}

double FaceScene::max_vertex_error(const State& a, const State& reference) const {
  std::vector<Eigen::Vector2f> pa, pr;
  geometry_.vertices_in_image(a, camera_, pa);
  geometry_.vertices_in_image(reference, camera_, pr);
  float lo = pr.front().x(), hi = lo;
  double worst = 0;
  for (std::size_t v = 0; v < pa.size(); ++v) {
    worst = std::max<double>(worst, (pa[v] - pr[v]).norm());
    lo = std::min(lo, pr[v].x());
    hi = std::max(hi, pr[v].x());
  }
  return worst / (hi - lo);
}

}  // namespace face::testing
