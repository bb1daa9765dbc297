#pragma once
// A whole video tracked in one call: what cca-track does for one input,
// without writing files, through the same code (the same rows, byte for byte
// once written with formats.h). Decoded with OpenCV (FFmpeg) a few frames
// ahead on a thread of its own, converted to grey; the faces of frame 0
// found at `start` (Start::automatic(): every face the detector finds, up to
// max_faces, each shape fitted over the first init_frames frames), the
// tracker trained on them and run on every later frame; with max_faces > 1,
// faces that come later are found every detect_every frames, and a face lost
// for forget_after frames is ended (it keeps its id if it comes back). With
// one face and no face in frame 0, it is looked for every detect_every
// frames and its rows begin where it is found (face_count 0 if it never is).

#include "cca_tracker/export.h"
#include "cca_tracker/model.h"
#include "cca_tracker/options.h"
#include "cca_tracker/start.h"
#include "cca_tracker/types.h"

#include <string>
#include <vector>

namespace cca_tracker {

// How a video's faces are found and followed (cca-track's options of the
// same names; its defaults).
struct CCA_TRACKER_API VideoOptions {
  int max_frames = 0;     // track at most this many frames (0: all)
  int max_faces = 1;      // faces tracked at once, each with its own face_id (1: the one face, never ended)
  int detect_every = 10;  // frames between searches for new faces (max_faces > 1, or while the one face is not found)
  int forget_after = 50;  // max_faces > 1: lost frames before a face is ended
  // Start::automatic(): one shape per face fitted to the landmarks of this
  // many first frames (1: frame 0 alone, as Tracker::add_stream does).
  int init_frames = 25;
  // Start::automatic(): a prior on the start's pitch, init_pitch_sigma_deg
  // degrees around init_pitch_deg (+: the face turned down), as cca-track's
  // --init-pitch-sigma and --init-pitch. 0: none, the pitch the landmarks
  // give. Landmarks hold pitch weakly; scripts/pitch_by_appearance.py finds
  // a video's from its frames (docs/TRACKING.md, "The pitch by appearance"),
  // held with a sigma of 0.2. Part of the several-frame fit: with
  // init_frames 1 (frame 0 alone) it is not used, as in cca-track.
  float init_pitch_deg = 0;
  float init_pitch_sigma_deg = 0;

  // Throws Error naming the first field that makes no sense.
  void check() const;
};

struct VideoTrack {
  // One per face and frame, in frame order and within a frame by face_id
  // (TRACK.csv's rows); with one face, one per frame read from the one where
  // the face starts (frame 0, unless Start::automatic() found none there).
  // FrameResult::frame is the frame's index in the video.
  std::vector<FrameResult> frames;
  int frame_count = 0;              // frames read
  int face_count = 0;               // faces found (ids 0 .. face_count − 1)
  double fps = 0;                   // as the container says (25 when it does not)
  int width = 0, height = 0;
  std::string backend;              // Tracker::backend_name()
  // The video ended clearly short of the frame count its header announces
  // (truncated or damaged): `frames` holds those before the damage.
  bool ended_early = false;
  std::string end_message;  // why, when ended_early
};

// Throws Error when the video is missing, unreadable or empty, when the
// start finds no face, or as Tracker does. `start` may be an INIT.json of
// several faces ({"faces": [...]}, at most max_faces).
CCA_TRACKER_API VideoTrack track_video(const std::string& path, const Start& start, const Model& model,
                                       const Options& options, const VideoOptions& video);
// The same with VideoOptions' defaults but for `max_frames` (0: all).
CCA_TRACKER_API VideoTrack track_video(const std::string& path, const Start& start, const Model& model,
                                       const Options& options = {}, int max_frames = 0);

}  // namespace cca_tracker
