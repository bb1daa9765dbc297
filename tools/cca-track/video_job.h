#pragma once
// One input of cca-track (a video, camera, stream or image folder) and
// everything that is its own: the decoder running ahead on its thread, the
// faces found in it (SourceFaces, faces/source_faces.h: each a stream of the
// shared MultiTracker, with an id that lasts), and its outputs. The tracking loop (track_loop.h) asks each
// job for the streams it has a frame for, tracks them all in one batch, and
// hands the results back.
//
// A job that fails (the source cannot be opened, breaks mid-way, has no
// face) ends alone: the others go on.

#include "faces/source_faces.h"
#include "io/atomic_file.h"
#include "io/decode_ahead.h"
#include "io/track_csv.h"
#include "io/video.h"
#include "track/multi_tracker.h"

#include <deque>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace face::tools {

struct JobSettings {
  std::string init;              // INIT.json, or auto
  std::string csv_path;          // TRACK.csv to write whole at the end, or empty
  std::string overlay_path;      // the video with the meshes drawn, or empty
  int max_frames = 0;            // 0: all
  int decode_ahead = 4;          // frames decoded ahead of the tracker
  std::optional<bool> keep_up;   // drop frames the tracker cannot keep up with (default: live sources)
  RosterOptions roster;          // max_faces 1: one face, never ended
  SourceOptions source;
};

// What every job shares: the model, the tracker (made once the inputs are
// open and their starts found, so that bad input fails first), the detector
// and fit, and the JSON lines output.
struct JobContext {
  const CandideModel& model;
  MultiTracker* tracker = nullptr;
  InitialFaces& initial_faces;
  DecodeSignal& signal;
  std::ostream* json_lines = nullptr;  // standard output for --out -, or none
};

class VideoJob {
 public:
  // Opens the source and starts decoding; a source that cannot be opened
  // makes a failed job (failure() says why), not an exception. Outputs are
  // opened here, so an unwritable path fails the whole run before training.
  VideoJob(std::string spec, JobSettings settings, const JobContext& context);

  // Finds the first faces (frame 0; for --init auto fitted over the first
  // frames); a failure ends the job. Needs no tracker yet.
  void find_start();
  // Adds their streams to context.tracker and writes frame 0's rows.
  void start();

  // Takes its next frame from the decoder if it has none waiting; false when
  // there is none yet. Frames a live source dropped are written as untracked.
  bool has_frame();
  // The streams to track on the waiting frame (after looking for new faces
  // on it); empty with `waits` set when a face's model is still training
  // and this source can wait for it (files).
  std::vector<StreamFrame> streams_to_track(bool& waits);
  // The results for the streams it listed, in order; writes the frame's rows.
  void finish_frame(std::span<const TrackedFrame> results);
  // A stream of this job that is not ready (to wait for when nothing else can go).
  std::optional<int> training_stream() const;

  // The face of tracker stream `stream` relocated in `grey`, or nothing.
  std::optional<State> relocate(int stream, const cv::Mat& grey);
  bool owns(int stream) const;

  bool running() const { return status_ == Status::kRunning; }
  // Ends the job with `why` (its rows so far are kept).
  void fail(const std::string& why);
  bool live() const;
  // Frames that cannot be tracked in time are reported, not waited for.
  bool keeps_up() const;
  // Ends the job: writes its CSV and overlay (the rows so far), reports.
  // Returns false when the job failed or its source ended short.
  bool close(const std::string& tool);
  const std::string& failure() const { return failure_; }
  const std::string& name() const { return spec_; }
  int frame_count_hint() const;
  int frames_done() const { return frames_; }

 private:
  enum class Status { kRunning, kEnded, kFailed };

  TimedFrame timed() const { return {frame_->index, frame_->timestamp_s, frame_->grey}; }
  void write_rows(const std::vector<FaceRow>& rows);
  // Rows for the waiting frame; it is done.
  void frame_done(const std::vector<FaceRow>& rows);

  std::string spec_;
  JobSettings settings_;
  const JobContext& context_;
  Status status_ = Status::kRunning;
  std::string failure_;
  std::unique_ptr<DecodeAhead> decoder_;
  std::deque<DecodedFrame> backlog_;  // frames read for the start, tracked first
  std::optional<DecodedFrame> frame_;  // the frame being tracked
  SourceFaces faces_;
  std::unique_ptr<AtomicTextFile> csv_;
  std::unique_ptr<AtomicVideoWriter> overlay_;
  int frames_ = 0;  // frames done (rows written for them)
  int dropped_ = 0;
};

}  // namespace face::tools
