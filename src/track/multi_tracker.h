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
//
// Training need not stall the other streams: a stream added with
// add_stream_async(), or being retrained, trains on a background thread
// while the others are tracked in batches that list only the streams ready
// (submit(std::span<const StreamFrame>)); the caller reports its frames
// meanwhile (untracked(s)) or keeps them for later. New models are taken
// into the backend on the caller's thread, between batches (at the start of
// submit(), the end of collect(), or in wait_ready()). The all-streams
// track()/submit() wait for every model instead, as training inside them did.

#include "backend/tracking_backend.h"
#include "track/loss_check.h"
#include "track/tracked_frame.h"
#include "track/training_workers.h"
#include "train/trained_face.h"

#include <cmath>
#include <exception>
#include <functional>
#include <future>
#include <memory>
#include <optional>
#include <span>
#include <vector>

namespace face {

// One stream's frame in a batch that lists some of the streams.
struct StreamFrame {
  int stream = 0;
  cv::Mat grey;  // 8-bit, the stream's frame size
};

// kTraining: its first model, or a retrained one, is on its way; kFailed:
// that training threw (wait_ready() rethrows it).
enum class StreamStatus { kTraining, kReady, kFailed };

// Finds stream `stream`'s face in `grey` after a loss: the state to restart
// from (same camera and shape units as the stream's), or nothing.
using Relocator = std::function<std::optional<State>(int stream, const cv::Mat& grey)>;

class MultiTracker {
 public:
  // `training_threads` background threads train the streams added with
  // add_stream_async() and the retrained ones (started on first use).
  MultiTracker(const TrackerOptions& options, std::unique_ptr<TrackingBackend> backend,
               std::shared_ptr<const SfiLayouts> layouts, int training_threads = 1);

  // Trains on the stream's first frame (8-bit grey) at b0, here and now;
  // returns its index.
  int add_stream(const FaceGeometry& geometry, const Camera& camera, const State& b0, const cv::Mat& first_grey);
  // The same, trained on a background thread (first_grey is copied): returns
  // the stream's index at once; it may be listed in submit() once ready().
  // Also while a batch is being tracked.
  int add_stream_async(const FaceGeometry& geometry, const Camera& camera, const State& b0, const cv::Mat& first_grey);
  // A stream whose model was trained already (train_face on its first frame
  // of `frame_size` at b0, with this tracker's options), e.g. on another
  // thread, or shared by many benchmark streams.
  int add_trained_stream(const FaceGeometry& geometry, const Camera& camera, const State& b0, cv::Size frame_size,
                         const TrainedFace& face);

  // Without one, a lost stream waits at its last trusted state for the face to return.
  void set_relocator(Relocator relocator) { relocator_ = std::move(relocator); }

  // Trained and registered with the backend: may be listed in submit().
  bool ready(int s) const { return status(s) == StreamStatus::kReady; }
  StreamStatus status(int s) const;
  // Blocks until stream s is ready (takes its model in); rethrows what its
  // training threw, as it was. Not between submit() and collect().
  void wait_ready(int s);
  // What to report for a frame of stream s that could not be tracked because
  // it is not ready: success 0, loss kTraining, confidence 0, the stream's
  // state (where it will start from), residual NaN, valid fraction 0.
  TrackedFrame untracked(int s) const;
  // Called on the training thread before each training of stream `s`
  // starts (tests hold a training back with it). Set it before adding.
  void set_training_hook(std::function<void(int stream)> hook) { training_hook_ = std::move(hook); }

  // The listed streams advance by one frame each (every one ready, each at
  // most once); the others keep their state, references and loss
  // bookkeeping. One result per listed frame, in the same order.
  std::vector<TrackedFrame> track(std::span<const StreamFrame> frames);
  // greys[s] is stream s's next frame; every stream advances (waiting for
  // the models still training: wait_ready()).
  std::vector<TrackedFrame> track(std::span<const cv::Mat> greys);

  // track() in two halves, so that a caller can decode the next frames while
  // the device works: submit() returns once the batch is on its way, and
  // collect() waits for it and judges every listed stream's frame (one
  // result each, in the order submit() listed them). The frames must stay
  // alive and unchanged until collect() returns.
  void submit(std::span<const StreamFrame> frames);
  void submit(std::span<const cv::Mat> greys);
  std::vector<TrackedFrame> collect();
  // Where stream s's next frame can be decoded into without a copy (see
  // TrackingBackend::frame_buffer; valid until s's next frame is submitted);
  // a plain image, copied in at submit(), while s is not ready.
  cv::Mat frame_buffer(int s, cv::Size size);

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
    // The pose's change over the last frame, for TrackerOptions::motion_prediction:
    // zero unless that frame and the one before were tracked in place, or
    // that frame was the redetection after a successful relocation.
    State motion = State::Zero();
    bool tracked_in_place = false;  // the last frame succeeded without a relocation
    // The last frame was relocated and succeeded: the face's motion is not
    // known, and a face coming back into view moves fast, so the next frame
    // starts from a fresh detection too and its motion is taken from the two
    // (MultiTracker::choose_starts).
    bool redetect = false;
    State redetected_from = State::Zero();  // that relocated frame's result
    int lost_run = 0;         // lost frames in a row
    bool whole_face_lost = false;  // the loss began with every region (or the whole residual) mismatched
    int mismatched_run = 0;   // relocated frames in a row that still did not match
    RegionBaseline regions = unseen_regions();  // SFI_1's region correlations over its recent trusted frames
    RegionVisibility seen = fully_seen_regions();  // how squarely its training saw each region
    int uniform_run = 0;      // the last of them in a row not partly covered (RecoveryOptions::retrain_after_partial)
    int retrains = 0;
    bool trusted = false;     // the last frame was trusted: its reference update is kept
    int backend_index = -1;   // −1 until its first model is registered
    std::future<TrainedFace> training{};  // valid while a model is on its way
    std::exception_ptr training_error{};  // what the last training (or registering it) threw
  };
  Stream& stream(int s);
  const Stream& stream(int s) const;
  // Queues the training of stream s at b0 on its frame `grey` (copied).
  void start_training(int s, const State& b0, const cv::Mat& grey);
  // Registers stream s's finished model with the backend (or records its failure).
  void install(int s);
  // install() for every finished training.
  void install_finished();
  // Throws std::logic_error naming why stream s cannot be listed in a batch.
  void check_listable(int s) const;
  // Where each listed stream starts this frame: relocated_ is true where its
  // relocator found the face after a loss, redetected_ where it found it
  // again on the frame after a relocation.
  void choose_starts(std::span<const StreamFrame> frames);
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
  // Starts retraining, at their relocated start, the suspects (positions in
  // the batch) whose face has changed.
  void retrain_changed(std::vector<int> suspects, std::span<const State> start, std::span<TrackedFrame> out);
  // Stream st's model saw some region obliquely and its current state sees
  // every region squarely (RegionLossOptions::reanchor_visibility).
  bool sees_more_squarely(const Stream& st) const;
  // Retrains stream s on `grey` at b0, from which it goes on once the new
  // model is in: its loss bookkeeping, motion and region baseline start again.
  void retrain_at(int s, const State& b0, const cv::Mat& grey);
  // Patch maps of `sfi` for every stream in `which` at its current state.
  void compute_maps(SfiKind sfi, std::span<const int> which);

  TrackerOptions options_;
  std::unique_ptr<TrackingBackend> backend_;
  std::shared_ptr<const SfiLayouts> layouts_;
  std::vector<StageSpec> stages_;
  std::vector<SfiKind> used_sfis_;  // each SFI the variant's stages use, once
  std::vector<std::vector<int>> stage_params_;
  std::vector<Stream> streams_;
  std::optional<RegionVisibilityMeter> pose_visibility_;  // of (*layouts_)[SfiKind::kPose]
  Relocator relocator_;
  std::function<void(int)> training_hook_;
  int training_threads_;
  // Between submit() and collect(): the batch's frames, starts and restarts.
  std::vector<StreamFrame> pending_frames_;
  std::vector<FrameRequest> requests_;
  std::vector<bool> relocated_;
  std::vector<bool> redetected_;
  bool pending_ = false;
  std::vector<StreamFrame> all_frames_;  // the all-streams submit's list
  std::vector<PatchMaps> maps_;
  std::vector<const PatchMaps*> map_pointers_;
  std::vector<int> backend_streams_;     // scratch: backend indices of a single pass
  // Last: its threads stop (queued trainings dropped, running ones finished)
  // before anything above goes.
  std::unique_ptr<TrainingWorkers> workers_;
};

}  // namespace face
