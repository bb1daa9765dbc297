#pragma once
// A whole video file tracked in one call (what cca-track does for one video,
// without writing files): decoded with OpenCV (FFmpeg), converted to grey,
// the tracker trained on frame 0 at `start` and run on every later frame.

#include "cca_tracker/export.h"
#include "cca_tracker/model.h"
#include "cca_tracker/options.h"
#include "cca_tracker/start.h"
#include "cca_tracker/types.h"

#include <string>
#include <vector>

namespace cca_tracker {

struct VideoTrack {
  std::vector<FrameResult> frames;  // one per frame read, frame 0 first
  double fps = 0;                   // as the container says (25 when it does not)
  int width = 0, height = 0;
  std::string backend;              // Tracker::backend_name()
  // The video ended clearly short of the frame count its header announces
  // (truncated or damaged): `frames` holds those before the damage.
  bool ended_early = false;
  std::string end_message;  // why, when ended_early
};

// Tracks at most `max_frames` frames (0: all). Throws Error when the video is
// missing, unreadable or empty, or as Tracker does.
CCA_TRACKER_API VideoTrack track_video(const std::string& path, const Start& start, const Model& model,
                                       const Options& options = {}, int max_frames = 0);

}  // namespace cca_tracker
