#pragma once
// N independent face trackers advanced together, one frame per stream per
// call, over one backend: a frame of every stream is one whole-frame batch
// (backend/tracking_backend.h), so a GPU backend covers every iteration of
// every stream with one submit. The host decides, per stream, whether a
// frame can be trusted (track/loss_check.h), and tells the backend with the
// next batch whether that frame's reference update (eq. 11) is kept.
//
// After a lost frame a stream restarts from its last trusted state, or from
// where its relocator (a face detector) finds the face; when the face is found
// but no longer matches the reference (options.recovery), the stream is
// retrained on that frame.

#include "backend/tracking_backend.h"
#include "track/tracked_frame.h"
#include "train/trained_face.h"

#include <cmath>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <vector>

namespace face {

// Finds stream `stream`'s face in `grey` after a loss: the state to restart
// from (same camera and shape units as the stream's), or nothing.
using Relocator = std::function<std::optional<State>(int stream, const cv::Mat& grey)>;

class MultiTracker {
 public:
  MultiTracker(const TrackerOptions& options, std::unique_ptr<TrackingBackend> backend,
               std::shared_ptr<const SfiLayouts> layouts);

  // Trains on the stream's first frame (8-bit grey) at b0; returns its index.
  int add_stream(const FaceGeometry& geometry, const Camera& camera, const State& b0, const cv::Mat& first_grey);
  // A stream whose model was trained already (train_face on its first frame
  // of `frame_size` at b0, with this tracker's options), e.g. on another
  // thread, or shared by many benchmark streams.
  int add_trained_stream(const FaceGeometry& geometry, const Camera& camera, const State& b0, cv::Size frame_size,
                         const TrainedFace& face);

  // Without one, a lost stream waits at its last trusted state for the face to return.
  void set_relocator(Relocator relocator) { relocator_ = std::move(relocator); }

  // greys[s] is stream s's next frame; every stream advances.
  std::vector<TrackedFrame> track(std::span<const cv::Mat> greys);

  // track() in two halves, so that a caller can decode the next frames while
  // the device works: submit() returns once the batch is on its way, and
  // collect() waits for it and judges every stream's frame. The frames must
  // stay alive and unchanged until collect() returns.
  void submit(std::span<const cv::Mat> greys);
  std::vector<TrackedFrame> collect();
  // Where stream s's next frame can be decoded into without a copy (see
  // TrackingBackend::frame_buffer); pass it to submit() in greys[s].
  cv::Mat frame_buffer(int s, cv::Size size) { return backend_->frame_buffer(s, size); }

  int stream_count() const { return static_cast<int>(streams_.size()); }
  const State& state(int s) const { return streams_.at(s).state; }
  const FaceGeometry& geometry(int s) const { return streams_.at(s).geometry; }
  const Camera& camera(int s) const { return streams_.at(s).camera; }
  double training_seconds(int s) const { return streams_.at(s).training_seconds; }
  int retrain_count(int s) const { return streams_.at(s).retrains; }
  const TrackerOptions& options() const { return options_; }
  TrackingBackend& backend() { return *backend_; }

 private:
  struct Stream {
    FaceGeometry geometry;
    Camera camera;
    State state;
    double training_seconds;
    cv::Size frame_size;
    float rest_depth;         // tz it was trained at
    State last_good;          // state of the last trusted frame
    int lost_run = 0;         // lost frames in a row
    int mismatched_run = 0;   // relocated frames in a row that still did not match
    int retrains = 0;
    bool trusted = false;     // the last frame was trusted: its reference update is kept
  };
  // Where each stream starts this frame; true where its relocator found the face.
  std::vector<bool> choose_starts(std::span<const cv::Mat> greys);
  // How well `sfi` at each stream's state matches its reference.
  struct SfiMatch {
    float normalized_residual = INFINITY;  // rms(x − x_ref) / std(x_ref) over the valid pixels
    float valid_fraction = 0;              // of the SFI's pixels
  };
  static SfiMatch match_of(const ResidualStats& stats, float pixels);
  // For the streams in `which`; indexed by stream (default entries elsewhere).
  std::vector<SfiMatch> match_references(SfiKind sfi, std::span<const int> which);
  // Marks stream s's frame lost or trusted and keeps its loss bookkeeping.
  void judge(int s, TrackedFrame& t, bool relocated);
  // Retrains, at their relocated start, the suspects whose face has changed.
  void retrain_changed(std::vector<int> suspects, std::span<const State> start, std::span<const cv::Mat> greys,
                       std::span<TrackedFrame> out);
  // Patch maps of `sfi` for every stream in `which` at its current state.
  void compute_maps(SfiKind sfi, std::span<const int> which);

  TrackerOptions options_;
  std::unique_ptr<TrackingBackend> backend_;
  std::shared_ptr<const SfiLayouts> layouts_;
  std::vector<StageSpec> stages_;
  std::vector<SfiKind> used_sfis_;  // each SFI the variant's stages use, once
  std::vector<std::vector<int>> stage_params_;
  std::vector<Stream> streams_;
  Relocator relocator_;
  // Between submit() and collect(): the batch's frames, starts and restarts.
  std::vector<cv::Mat> pending_greys_;
  std::vector<FrameRequest> requests_;
  std::vector<bool> relocated_;
  bool pending_ = false;
  std::vector<PatchMaps> maps_;
  std::vector<const PatchMaps*> map_pointers_;
};

}  // namespace face
