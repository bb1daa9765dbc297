#pragma once
// The automatic start from several frames: one person's shape units, and a
// pose and animation state per frame, fitted together to the 68 landmarks of
// frames 0..K−1 (e.g. the first second) by Levenberg-Marquardt, under
// Gaussian priors:
//   landmarks: each point's error over the face's width, divided by
//     landmark_sigma and weighted as init/landmark_map.h says;
//   shape unit j: the rms displacement it gives the vertices it moves, over the
//     face width, divided by shape_sigma (head height: see its option) — a
//     prior on how far a person's face lies from Candide's mean face, in the
//     same units as the landmark error,
//     weighed against the frames' mean error rather than their sum (the prior
//     is scaled by √K): a detector's errors on one person repeat from frame to
//     frame (a bias, not noise), so K frames do not know the shape K times
//     better than one;
//   animation unit k in each frame: its value over animation_sigma[k];
//   head motion: over three consecutive frames, the pose's second difference
//     (its change of velocity) over rotation_smoothness_deg (angles) and
//     translation_smoothness (tx, ty; 3× for tz): a head moves smoothly at
//     video rates, while a detector's per-frame jitter does not, and the pose
//     of a near-frontal face from 2-D points alone is noisy in pitch (a pixel
//     of landmark noise is several degrees of pitch).
// Landmarks that sit off their vertex in every frame are then weighed down
// (robust_rounds). A frame whose landmarks are missing (nullopt) is left out. Frame 0 must
// have landmarks: the tracker starts there.

#include "geometry/camera.h"
#include "model/candide_model.h"
#include "init/init_fit.h"

#include <Eigen/Core>

#include <array>
#include <optional>
#include <span>
#include <vector>

namespace face {

struct LandmarkSequenceFitOptions {
  float landmark_sigma = 0.03f;  // a landmark's error, in face widths (dlib: ~0.02 jitter, biases up to ~0.07)
  float shape_sigma = 0.03f;     // a shape unit's rms vertex displacement across people, in face widths
  // Candide's "Head height" unit moves the chin and the lower jaw line (and
  // the forehead) against the inner face: it is where a detector's jaw line,
  // loosely tied to Candide's contour, is absorbed. Held to shape_sigma like
  // the other units, that mismatch goes into the pitch instead (docs/TRACKING.md,
  // "The head height's prior"), so its spread is shape_sigma times this.
  float head_height_sigma_scale = 30.0f;
  // Per tracked unit (state order): how far from neutral a face is at the start.
  std::array<float, kAnimationSize> animation_sigma{0.4f, 0.4f, 0.4f, 0.4f, 0.4f, 0.4f, 0.6f, 0.04f, 0.04f};
  float rotation_smoothness_deg = 0.5f;  // degrees per frame² (0: frames independent)
  float translation_smoothness = 0.01f;  // model units per frame² (0: frames independent)
  int iterations = 60;  // Levenberg-Marquardt iterations at most
  // A prior on the head's pitch over the frames (counted once), in degrees
  // (0: none). 2-D points hold pitch weakly: it trades off against the brow,
  // nose and chin shape units, and where a detector puts its points decides
  // it. Its centre is level unless the camera is known to look up or down at
  // the face, or the pitch was found otherwise (scripts/pitch_by_appearance.py).
  float pitch_sigma_deg = 0.0f;
  float pitch_center_deg = 0.0f;
  // Refits with Cauchy weights on each landmark's mean error (see the .cpp; 0: plain least squares).
  int robust_rounds = 0;

  void Check() const;  // throws std::invalid_argument naming the offending field
};

struct LandmarkSequenceFit {
  InitialFace face;          // frame 0: camera, shape units, b0; fit_rms_px of frame 0
  std::vector<State> states;  // per frame given (frames left out: their entry is NaN)
  int frames_used = 0;
  float rms_px = 0;  // over every frame used
};

// `landmarks68[k]`: frame k's 68 iBUG points, or nullopt. Throws
// std::invalid_argument when frame 0 has none, a set is not 68 points, or the
// fit leaves the face outside the frame or behind the camera.
LandmarkSequenceFit fit_landmark_sequence(std::span<const std::optional<std::vector<Eigen::Vector2f>>> landmarks68,
                                          const CandideModel& model, const Camera& camera, cv::Size frame_size,
                                          const LandmarkSequenceFitOptions& options = {});

}  // namespace face
