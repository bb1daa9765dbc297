#pragma once
// Tracks faces through frames: one or more independent streams (one face in
// one video each), advanced together one frame per stream per call on one
// backend, so a GPU covers every stream with one submit.
//
//   cca_tracker::Tracker tracker(cca_tracker::Model{}, options);
//   tracker.add_stream(cca_tracker::Start::automatic(), first_frame);
//   for (const cv::Mat& frame : next_frames) print(tracker.track(frame));
//
// A Tracker is not safe to call from several threads at once; separate
// Trackers are independent.

#include "cca_tracker/export.h"
#include "cca_tracker/model.h"
#include "cca_tracker/options.h"
#include "cca_tracker/start.h"
#include "cca_tracker/types.h"

#include <opencv2/core.hpp>

#include <memory>
#include <span>
#include <string>
#include <vector>

namespace cca_tracker {

class CCA_TRACKER_API Tracker {
 public:
  // Chooses the backend now. Throws Error on bad options, or when
  // options.backend is "vulkan" and no (or not the named) device is usable.
  explicit Tracker(const Model& model, const Options& options = {});
  ~Tracker();
  Tracker(Tracker&&) noexcept;
  Tracker& operator=(Tracker&&) noexcept;

  // Starts a stream on its first frame (8-bit grey, BGR or BGRA; 16-bit is
  // scaled to 8) and trains the tracker on it; returns the stream's index.
  // latest(index) is then the start (frame 0). Throws Error when the start
  // cannot be resolved (malformed INIT.json, no face found, face outside the
  // frame). Streams may be added at any time and may differ in size.
  int add_stream(const Start& start, const cv::Mat& first_frame);
  int add_stream(const Start& start, const GreyImage& first_frame);

  // Advances every stream by one frame: frames[s] is stream s's next frame,
  // of the size its first frame had. A stream whose video has ended can be
  // given its last frame again (and its result ignored). Returns one result
  // per stream. Frames are read during the call only.
  std::vector<FrameResult> track(std::span<const cv::Mat> frames);
  std::vector<FrameResult> track(std::span<const GreyImage> frames);
  // The same with exactly one stream.
  FrameResult track(const cv::Mat& frame);
  FrameResult track(const GreyImage& frame);

  int stream_count() const;
  // Stream s's last result (frame 0 right after add_stream).
  const FrameResult& latest(int stream) const;
  // The backend it runs on, e.g. "cpu (avx2, 2 threads)" or "vulkan (NVIDIA ...)".
  const std::string& backend_name() const;
  const Model& model() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cca_tracker
