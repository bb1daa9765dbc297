#pragma once
// `cca-synth overlay`: draws the mesh of any TRACK.csv (tracker output or
// truth.csv) on its video, so one can look at how well it sits; optionally
// saves every N-th overlaid frame as a PNG.

#include "model/candide_model.h"

#include <filesystem>

namespace face::synth {

struct OverlayOptions {
  std::filesystem::path video;      // the frames
  std::filesystem::path track_csv;  // the mesh per frame (rows matched by their frame number)
  std::filesystem::path out;        // overlaid video: .avi is MJPEG, anything else H.264
  int png_every = 0;                // also save every N-th frame as PNG (0: none)
  std::filesystem::path png_dir;    // where the PNGs go (created); required with png_every

  void Check() const;  // throws std::invalid_argument with a one-line reason
};

// Returns the number of frames written. Frames whose row says success = 0 get
// a red mesh, the others green; frames with no row get none. A track of
// several faces (a face_id column) draws every face of a frame, each in its
// id's colour and labelled with its id.
int write_overlay_video(const CandideModel& model, const OverlayOptions& options);

}  // namespace face::synth
