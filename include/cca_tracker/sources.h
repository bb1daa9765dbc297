#pragma once
// Every face of several frame sources (videos, cameras, a GStreamer
// element's stream), fed a frame at a time: what track_video and cca-track
// do for each of their inputs, pushed instead of read. Each source's faces
// are found at its start and every detect_every frames later, keep their
// face_id, are relocated when lost and ended after forget_after lost frames
// (VideoOptions). All the sources' faces run on one backend: one call to
// track() advances any subset of the sources by a frame each in one batch
// (one submit on a GPU), so a source with no frame ready is not waited for
// and not re-tracked.
//
//   cca_tracker::SourceTracker sources(cca_tracker::Model{}, options);
//   cca_tracker::VideoOptions faces;
//   faces.max_faces = 4;
//   const int a = sources.add_source(cca_tracker::Start::automatic(), first_frame_a, faces).source;
//   for (...) for (const auto& rows : sources.track(frames_ready)) print(rows);
//
// Not safe to call from several threads at once; separate objects are
// independent.

#include "cca_tracker/export.h"
#include "cca_tracker/model.h"
#include "cca_tracker/options.h"
#include "cca_tracker/start.h"
#include "cca_tracker/types.h"
#include "cca_tracker/video.h"

#include <opencv2/core.hpp>

#include <memory>
#include <span>
#include <string>
#include <vector>

namespace cca_tracker {

// A source's next frame: 8-bit grey, BGR or BGRA (cv::Mat) or a GreyImage,
// the size of its first frame; read during the call only.
struct SourceFrame {
  int source = 0;
  cv::Mat image;      // used when not empty
  GreyImage grey{};   // else this
  double timestamp_s = 0;  // the frame's time in its source (rows only carry its index)
};

// The rows of one frame of one source: one FrameResult per face (face_id
// order); frame is the frame's index in its source (0: the start).
struct SourceRows {
  int source = 0;
  int frame = 0;
  std::vector<FrameResult> faces;
};

class CCA_TRACKER_API SourceTracker {
 public:
  // Chooses the backend now. Throws Error on bad options, or when
  // options.backend is "vulkan" and no (or not the named) device is usable.
  explicit SourceTracker(const Model& model, const Options& options = {});
  ~SourceTracker();
  SourceTracker(SourceTracker&&) noexcept;
  SourceTracker& operator=(SourceTracker&&) noexcept;

  // Starts a source on `first_frames` [0] (frame 0) and gives frame 0's rows
  // (the start; SourceRows::source is the new source's index). With
  // Start::automatic() the detector's faces of frame 0 start (up to
  // faces.max_faces), each shape fitted to its landmarks over all of
  // `first_frames` (at most faces.init_frames of them; pass frames 1.. to
  // track() afterwards as well); other starts use frame 0 alone (an INIT.json
  // file may hold several faces). faces.max_frames is not used here. With
  // Start::automatic() and no face in frame 0 the source starts with none and
  // track() looks for faces every faces.detect_every frames. Throws Error
  // when the start cannot be resolved (before anything is added).
  SourceRows add_source(const Start& start, std::span<const cv::Mat> first_frames, const VideoOptions& faces = {});
  SourceRows add_source(const Start& start, const cv::Mat& first_frame, const VideoOptions& faces = {});
  SourceRows add_source(const Start& start, const GreyImage& first_frame, const VideoOptions& faces = {});

  // Advances each listed source (each at most once, any subset) by one
  // frame, all in one batch; returns their rows in the order listed. A new
  // face found in a frame is trained before this returns.
  std::vector<SourceRows> track(std::span<const SourceFrame> frames);

  int source_count() const;
  // Faces found so far in `source` (ids 0 .. count − 1).
  int face_count(int source) const;
  // The backend it runs on, e.g. "cpu (avx2, 2 threads)" or "vulkan (NVIDIA ...)".
  const std::string& backend_name() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cca_tracker
