#pragma once
// How well a track matches the truth (synthetic ground truth, or another
// track): vertex errors in units of the face width, lost frames, per-unit
// animation errors and pose errors.
//
// Face width of a frame: the width of the bounding box of the truth vertices
// in that frame (it shrinks with yaw, as the face does on screen).

#include "io/track_csv.h"

#include <array>
#include <vector>

namespace face {

struct TrackMetrics {
  int frames = 0;  // frames present in both files
  double mean_vertex_error = 0;  // mean over frames of the mean vertex error / face width
  double p95_vertex_error = 0;   // 95th percentile over frames of that per-frame error
  double max_vertex_error = 0;
  int lost_frames = 0;      // per-frame error above `lost_threshold`
  double lost_threshold = 0.1;
  int reported_failures = 0;  // frames the track itself marks success = 0
  std::array<double, 3> rotation_error_deg{};  // mean |Δ| of rx, ry, rz
  std::array<double, 3> translation_error{};   // mean |Δ| of tx, ty, tz, model units
  std::array<double, kAnimationSize> animation_error{};  // mean |Δ| per unit
  std::vector<double> per_frame_error;  // per frame, in truth order
};

// Frames are matched by their frame number. Throws if no frame matches or the
// vertex counts differ.
TrackMetrics compare_tracks(const std::vector<TrackRow>& track, const std::vector<TrackRow>& truth,
                            double lost_threshold = 0.1);

}  // namespace face
