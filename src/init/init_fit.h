#pragma once
// Turns an INIT.json into the tracker's starting point: the camera, the
// person's shape units and the state b0. Fields given are used as they are;
// missing ones are fitted by least squares (Levenberg-Marquardt) to
// vertices_2d or landmarks68 (init/landmark_map.h), or default to 0.

#include "io/init_json.h"
#include "model/candide_model.h"

#include <opencv2/core.hpp>

#include <vector>

namespace face {

struct InitialFace {
  Camera camera;
  std::vector<float> shape_units;  // one per model shape unit
  State state = State::Zero();     // b0
  float fit_rms_px = 0;            // rms reprojection error of the fit (0 if nothing was fitted)
};

// Throws std::invalid_argument when neither a pose nor 2-D points are given,
// when the points are degenerate, or when the face ends up outside the frame.
InitialFace resolve_init(const InitSpec& spec, const CandideModel& model, cv::Size frame_size);

}  // namespace face
