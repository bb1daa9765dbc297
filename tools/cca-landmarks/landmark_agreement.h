#pragma once
// How well a track's Candide points agree with dlib's 68 landmarks, frame by
// frame, over the matched points of init/landmark_map.h. Every distance is
// divided by that frame's distance between dlib's outer eye corners
// (landmarks 36 and 45), so 0.1 is a tenth of the eye-corner distance.

#include "io/track_csv.h"

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace face {

using Landmarks68 = std::optional<std::vector<Eigen::Vector2f>>;  // nullopt: dlib found no face

struct FrameAgreement {
  int frame = 0;
  bool dlib_found = false;
  bool track_success = false;
  // NaN where undefined: no dlib face in this frame (all five), or none in the
  // previous frame (dlib_jitter, track_motion), or frame 0 (both motions).
  double error = 0;          // mean |tracked vertex - dlib landmark|, all matched points
  double error_no_jaw = 0;   // the same without the jaw line (iBUG 0-16)
  double dlib_jitter = 0;    // mean displacement of dlib's matched landmarks since the previous frame
  double track_motion = 0;   // mean displacement of the tracked matched vertices since the previous frame
  // dlib's eye opening (eye aspect ratio, both eyes' mean): lid-to-lid
  // distances (37-41, 38-40; 43-47, 44-46) over twice the corner distance
  // (36-39; 42-45). Not normalized; it drops towards 0 in a blink.
  double dlib_eye_opening = 0;
};

// `dlib[k]` and `track[k]` are frame k. Throws std::invalid_argument when a
// track row lacks the matched vertices or a landmark set is not 68 points.
std::vector<FrameAgreement> measure_agreement(const std::vector<Landmarks68>& dlib, const std::vector<TrackRow>& track);

struct Statistic {
  int frames = 0;  // frames where the value is defined
  double mean = 0, median = 0, p95 = 0, max = 0;
  int max_frame = -1;
};

// Over the frames where `value` is defined (not NaN).
Statistic summarize(const std::vector<FrameAgreement>& frames, double FrameAgreement::*value);

}  // namespace face
