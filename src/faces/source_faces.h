#pragma once
// The faces of one frame source over time, fed one grey frame at a time:
// the start (given faces, or the detector's faces of frame 0 with their
// shapes fitted over the first frames), a search for new faces every
// `detect_every` frames, which face is which (FaceRoster: ids that last,
// lost faces relocated, ended and coming back), and one TrackRow per face
// and frame with its face_id. Each face is a stream of a MultiTracker that
// the caller shares between sources: for every frame the caller asks for
// the streams to track, tracks them (in one batch with other sources'
// streams if it likes) and hands the results back.
//
// cca-track (tools/cca-track/video_job.h, with decoding and files) and the
// library's track_video (src/api/video.cpp) both run a source through this
// class, so they write the same rows.

#include "detect/face_roster.h"
#include "faces/initial_faces.h"
#include "io/track_csv.h"
#include "track/multi_tracker.h"

#include <opencv2/core.hpp>

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace face {

// One frame of a source: its index (from 0), its time and its 8-bit grey image.
struct TimedFrame {
  int index = 0;
  double timestamp_s = 0;
  cv::Mat grey;
};

// One face on one frame: its TRACK.csv row (with face_id), and all that the
// tracker said about it (why lost, relocated, retrained).
struct FaceRow {
  TrackRow row;
  TrackedFrame tracked;
};

class SourceFaces {
 public:
  // `initial` (the detector and the --init auto fit) is shared by every
  // source and must outlive this object; `name` names the source in messages.
  // With roster.max_faces 1 the one face is never ended, and is relocated
  // wherever the detector finds a face (as cca-track has always done).
  SourceFaces(InitialFaces& initial, const RosterOptions& roster, std::string name);

  // The start, before any tracker: the faces in `first[0]` found by the
  // detector (--init auto), each with its shape fitted to the landmarks of
  // all of `first` (the source's first frames, as many as
  // InitialFaces::auto_frames()). With no face in first[0] the source starts
  // with none and looks for faces every roster.detect_every frames (with
  // max_faces 1 until it has found one); a face found later has its
  // shape fitted on that frame alone. With `fit`, the start's landmark fit
  // takes those priors (checked) instead of `initial`'s: e.g. a pitch found
  // for this source alone.
  void find_start(std::span<const cv::Mat> first);
  void find_start(std::span<const cv::Mat> first, const LandmarkSequenceFitOptions& fit);
  // Or faces given (`from`: an INIT.json, resolved on frame 0); throws when
  // they are more than max_faces.
  void set_start(std::vector<InitialFace> faces, const std::string& from);
  // Adds the start's faces to `tracker` (trained in the background) on
  // frame 0 and gives frame 0's rows (the start). `tracker` must outlive
  // this object.
  std::vector<FaceRow> start(MultiTracker& tracker, const TimedFrame& frame0);

  // The streams to track on `frame` (after looking for new faces on it).
  // When a face's model is still training: with `keep_up` (a live source)
  // that face is left out and reported untracked; without, nothing is
  // listed and `waits` is set: wait for training_stream() and ask again.
  std::vector<StreamFrame> streams_to_track(const TimedFrame& frame, bool keep_up, bool& waits);
  // The results for the streams it listed, in order: the frame's rows.
  std::vector<FaceRow> finish_frame(std::span<const TrackedFrame> results);
  // A frame that could not be tracked (a live frame dropped): its rows, each
  // face at its last state, untracked.
  std::vector<FaceRow> skip_frame(const TimedFrame& frame);
  // A stream of this source whose model is not ready (to wait for).
  std::optional<int> training_stream() const;

  // The face of tracker stream `stream` relocated in `grey`, or nothing.
  std::optional<State> relocate(int stream, const cv::Mat& grey);
  bool owns(int stream) const;

  int face_count() const { return static_cast<int>(faces_.size()); }
  int lost() const { return lost_; }
  int relocated() const { return relocated_; }
  int retrained() const { return retrained_; }

 private:
  struct Face {
    int id = 0;
    int stream = -1;
    InitialFace init;     // camera and shape units
    int first_frame = 0;  // where it was found: its row there is the start, not tracked
    bool ended = false;
  };

  bool several() const { return roster_options_.max_faces > 1; }
  // New faces are looked for with several, and with one until it is found.
  bool searching() const { return several() || faces_.empty(); }
  void add_face(const InitialFace& init, const cv::Mat& grey);
  // New faces, and ended ones coming back, on the current frame.
  void search(const cv::Mat& grey);
  const std::vector<FaceDetection>& detections(const cv::Mat& grey);
  FaceRow row_of(const Face& face, const TrackedFrame& t) const;

  InitialFaces& initial_;
  RosterOptions roster_options_;
  std::string name_;
  MultiTracker* tracker_ = nullptr;
  std::vector<InitialFace> start_faces_;  // found or given before start()
  std::optional<TimedFrame> frame_;       // the frame being tracked
  std::vector<int> listed_;               // face ids of the streams listed for it, in order
  std::vector<Face> faces_;               // indexed by id
  FaceRoster roster_;
  // The detector's faces in the frame being tracked (detected once per frame).
  int detected_frame_ = -1, searched_frame_ = -1;
  std::vector<FaceDetection> detections_;
  int lost_ = 0, relocated_ = 0, retrained_ = 0;
};

// The box around a row's vertices in the image (empty when none is finite).
cv::Rect2f image_box(const TrackRow& row);

}  // namespace face
