#pragma once
// The scene every cca-microbench benchmark runs on: the Candide model, its
// SFI layouts and one textured 360×288 frame with the face at b0.
#include "geometry/camera.h"
#include "model/face_geometry.h"
#include "model/model_locator.h"
#include "model/wfm_parser.h"
#include "sfi/sfi_sampler.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <memory>

namespace microbench {

struct Fixture {
  face::CandideModel model = face::load_wfm(face::locate_model(""));
  face::FaceGeometry geometry{model, {}};
  std::shared_ptr<const face::SfiLayouts> layouts = face::SfiLayouts::build(model);
  cv::Mat frame;
  face::Camera camera = face::Camera::default_for(360, 288);
  face::State b0 = face::State::Zero();

  Fixture() {
    // A textured frame; the face covers about 130 px like the paper's video.
    frame.create(288, 360, CV_8UC1);
    cv::RNG rng(1);
    rng.fill(frame, cv::RNG::UNIFORM, 0, 256);
    cv::GaussianBlur(frame, frame, {0, 0}, 1.5);
    b0[face::kTz] = 3.4f;
  }
  static Fixture& get() {
    static Fixture f;
    return f;
  }
};

}  // namespace microbench
