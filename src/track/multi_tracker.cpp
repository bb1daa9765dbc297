#include "track/multi_tracker.h"

#include "track/loss_check.h"
#include "train/region_visibility.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace face {
namespace {

void check_start(const State& b0) {
  if (!is_usable(b0)) throw std::invalid_argument("the initial state must be finite with tz > 0");
}

}  // namespace

MultiTracker::MultiTracker(const TrackerOptions& options, std::unique_ptr<TrackingBackend> backend,
                           std::shared_ptr<const SfiLayouts> layouts, int training_threads)
    : options_(options), backend_(std::move(backend)), layouts_(std::move(layouts)), training_threads_(training_threads) {
  options_.Check();
  if (!backend_ || !layouts_) throw std::invalid_argument("the multi-stream tracker needs a backend and SFI layouts");
  pose_visibility_.emplace((*layouts_)[SfiKind::kPose]);
  if (training_threads_ < 1)
    throw std::invalid_argument("the multi-stream tracker needs at least 1 training thread, not " +
                                std::to_string(training_threads_));
  stages_ = variant_stages(options_.variant);
  for (const StageSpec& spec : stages_)
    if (std::find(used_sfis_.begin(), used_sfis_.end(), spec.sfi) == used_sfis_.end()) used_sfis_.push_back(spec.sfi);
  for (const StageSpec& spec : stages_) {
    std::vector<int> params;
    for (ParamGroup g : spec.groups) {
      const auto p = group_params(g);
      params.insert(params.end(), p.begin(), p.end());
    }
    stage_params_.push_back(std::move(params));
  }
}

MultiTracker::Stream& MultiTracker::stream(int s) {
  if (s < 0 || s >= stream_count())
    throw std::out_of_range("no stream " + std::to_string(s) + " (the tracker has " + std::to_string(stream_count()) +
                            ")");
  return streams_[static_cast<std::size_t>(s)];
}

const MultiTracker::Stream& MultiTracker::stream(int s) const { return const_cast<MultiTracker*>(this)->stream(s); }

int MultiTracker::add_stream(const FaceGeometry& geometry, const Camera& camera, const State& b0,
                             const cv::Mat& first_grey) {
  check_start(b0);  // before training, which takes a while
  return add_trained_stream(geometry, camera, b0, first_grey.size(),
                            train_face(geometry, camera, b0, first_grey, options_, *layouts_));
}

int MultiTracker::add_trained_stream(const FaceGeometry& geometry, const Camera& camera, const State& b0,
                                     cv::Size frame_size, const TrainedFace& face) {
  check_start(b0);
  if (pending_) throw std::logic_error("MultiTracker: a stream is added while frames are being tracked");
  Stream stream{geometry, camera, b0, face.training_seconds, frame_size, b0[kTz], b0};
  stream.backend_index = backend_->add_stream(face, geometry, camera, frame_size);
  stream.seen = face.pose_regions_seen;
  streams_.push_back(std::move(stream));
  return stream_count() - 1;
}

int MultiTracker::add_stream_async(const FaceGeometry& geometry, const Camera& camera, const State& b0,
                                   const cv::Mat& first_grey) {
  check_start(b0);
  if (first_grey.empty() || first_grey.type() != CV_8UC1)
    throw std::invalid_argument("a stream's first frame must be an 8-bit grey image");
  streams_.push_back(Stream{geometry, camera, b0, 0.0, first_grey.size(), b0[kTz], b0});
  const int s = stream_count() - 1;
  start_training(s, b0, first_grey);
  return s;
}

void MultiTracker::start_training(int s, const State& b0, const cv::Mat& grey) {
  if (!workers_) workers_ = std::make_unique<TrainingWorkers>(training_threads_);
  Stream& st = stream(s);
  st.training_error = nullptr;
  // The job owns copies of all it reads: the caller may reuse the frame's
  // memory, and the stream may move in streams_ meanwhile.
  st.training = workers_->queue([geometry = st.geometry, camera = st.camera, b0, grey = grey.clone(),
                                 options = options_, layouts = layouts_, hook = training_hook_,
                                 s](TrainingScratch& scratch) {
    if (hook) hook(s);
    return train_face(geometry, camera, b0, grey, options, *layouts, &scratch);
  });
}

void MultiTracker::install(int s) {
  Stream& st = stream(s);
  try {
    const TrainedFace face = st.training.get();
    if (st.backend_index < 0) {
      st.backend_index = backend_->add_stream(face, st.geometry, st.camera, st.frame_size);
      st.training_seconds = face.training_seconds;
    } else {
      backend_->replace_stream(st.backend_index, face);
    }
    st.seen = face.pose_regions_seen;
  } catch (...) {
    st.training_error = std::current_exception();
  }
}

void MultiTracker::install_finished() {
  for (int s = 0; s < stream_count(); ++s) {
    std::future<TrainedFace>& f = streams_[static_cast<std::size_t>(s)].training;
    if (f.valid() && f.wait_for(std::chrono::seconds(0)) == std::future_status::ready) install(s);
  }
}

StreamStatus MultiTracker::status(int s) const {
  const Stream& st = stream(s);
  if (st.training.valid()) return StreamStatus::kTraining;
  if (st.training_error || st.backend_index < 0) return StreamStatus::kFailed;
  return StreamStatus::kReady;
}

void MultiTracker::wait_ready(int s) {
  Stream& st = stream(s);
  if (st.training.valid()) {
    if (pending_)
      throw std::logic_error("MultiTracker::wait_ready(" + std::to_string(s) +
                             ") between submit() and collect(): collect() first (new models join between batches)");
    st.training.wait();
    install(s);
  }
  if (st.training_error) std::rethrow_exception(st.training_error);
}

void MultiTracker::check_listable(int s) const {
  switch (status(s)) {
    case StreamStatus::kReady: return;
    case StreamStatus::kTraining:
      throw std::logic_error("stream " + std::to_string(s) +
                             " is listed in a batch while its model is still training (list it once ready())");
    case StreamStatus::kFailed: break;
  }
  std::string why = "unknown error";
  try {
    std::rethrow_exception(stream(s).training_error);
  } catch (const std::exception& e) {
    why = e.what();
  } catch (...) {
  }
  throw std::logic_error("stream " + std::to_string(s) + " is listed in a batch but its training failed: " + why);
}

TrackedFrame MultiTracker::untracked(int s) const {
  TrackedFrame t;
  t.state = stream(s).state;
  t.success = false;
  t.loss = LossReason::kTraining;
  t.confidence = 0;
  t.normalized_residual = NAN;
  t.valid_fraction = 0;
  return t;
}

cv::Mat MultiTracker::frame_buffer(int s, cv::Size size) {
  const Stream& st = stream(s);
  // Only a ready stream's buffer is sure to be submitted soon; the backend
  // may not even know the stream yet.
  if (!ready(s)) return cv::Mat(size, CV_8UC1);
  return backend_->frame_buffer(st.backend_index, size);
}

void MultiTracker::compute_maps(SfiKind sfi, std::span<const int> which) {
  maps_.resize(streams_.size());
  map_pointers_.clear();
  for (int s : which) {
    patch_maps_at(streams_[s].geometry, streams_[s].camera, streams_[s].state, (*layouts_)[sfi], maps_[s]);
    map_pointers_.push_back(&maps_[s]);
  }
}

void MultiTracker::choose_starts(std::span<const StreamFrame> frames) {
  relocated_.assign(frames.size(), false);
  redetected_.assign(frames.size(), false);
  // Starts stream frame i where the relocator finds the face; false where it has none or finds none.
  auto detect = [&](std::size_t i, Stream& st) {
    if (!relocator_) return false;
    const std::optional<State> found = relocator_(frames[i].stream, frames[i].grey);
    if (found) st.state = clamp_animation(*found);
    return found.has_value();
  };
  for (std::size_t i = 0; i < frames.size(); ++i) {
    Stream& st = streams_[static_cast<std::size_t>(frames[i].stream)];
    if (st.lost_run == 0) {
      if (st.redetect) {
        st.redetect = false;
        st.redetected_from = st.state;
        redetected_[i] = detect(i, st);
      }
      continue;
    }
    // Where the last frames left the state is not to be trusted: an occluder
    // or a cut drags it anywhere. After hold_frames, follow it anyway.
    if (st.lost_run <= options_.recovery.hold_frames) st.state = st.last_good;
    if ((st.lost_run - 1) % options_.recovery.relocate_every == 0) relocated_[i] = detect(i, st);
  }
}

std::vector<TrackedFrame> MultiTracker::track(std::span<const StreamFrame> frames) {
  submit(frames);
  return collect();
}

std::vector<TrackedFrame> MultiTracker::track(std::span<const cv::Mat> greys) {
  submit(greys);
  return collect();
}

void MultiTracker::submit(std::span<const cv::Mat> greys) {
  if (pending_) throw std::logic_error("MultiTracker::submit: collect() the previous frames first");
  if (greys.size() != streams_.size())
    throw std::invalid_argument("track() got " + std::to_string(greys.size()) + " frames for " +
                                std::to_string(streams_.size()) + " streams");
  for (int s = 0; s < stream_count(); ++s) wait_ready(s);
  all_frames_.resize(greys.size());
  for (std::size_t s = 0; s < greys.size(); ++s) all_frames_[s] = {static_cast<int>(s), greys[s]};
  submit(all_frames_);
}

void MultiTracker::submit(std::span<const StreamFrame> frames) {
  if (pending_) throw std::logic_error("MultiTracker::submit: collect() the previous frames first");
  install_finished();
  std::vector<bool> listed(streams_.size(), false);
  for (const StreamFrame& f : frames) {
    const Stream& st = stream(f.stream);
    if (listed[static_cast<std::size_t>(f.stream)])
      throw std::invalid_argument("stream " + std::to_string(f.stream) + " is listed twice in one batch");
    listed[static_cast<std::size_t>(f.stream)] = true;
    check_listable(f.stream);
    if (f.grey.size() != st.frame_size)
      throw std::invalid_argument("stream " + std::to_string(f.stream) + "'s frame changed size from " +
                                  std::to_string(st.frame_size.width) + "×" + std::to_string(st.frame_size.height) +
                                  " to " + std::to_string(f.grey.cols) + "×" + std::to_string(f.grey.rows));
  }
  for (const StreamFrame& f : frames) backend_->set_frame(stream(f.stream).backend_index, f.grey);
  pending_frames_.assign(frames.begin(), frames.end());
  choose_starts(frames);
  requests_.resize(frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const Stream& st = streams_[static_cast<std::size_t>(frames[i].stream)];
    requests_[i].stream = st.backend_index;
    // Where the last frames were lost or relocated, st.motion is zero.
    requests_[i].start = st.lost_run == 0 && !relocated_[i] && !redetected_[i]
                             ? State(st.state + options_.motion_prediction * st.motion)
                             : st.state;
    requests_[i].commit_reference = st.trusted;
  }
  // Without a refinement (options_.refinement off) no stage has one, and refine_from is moot.
  backend_->submit(requests_, {options_.iterations, options_.alpha, options_.first_step, options_.step,
                               options_.eyes_step, options_.refinement.from_iteration});
  pending_ = true;
}

std::vector<TrackedFrame> MultiTracker::collect() {
  if (!pending_) throw std::logic_error("MultiTracker::collect without submitted frames");
  pending_ = false;
  const std::span<const FrameResult> results = backend_->collect();
  const auto pixels = static_cast<float>((*layouts_)[SfiKind::kPose].pixel_count());
  const std::size_t n = pending_frames_.size();
  std::vector<TrackedFrame> out(n);
  std::vector<int> suspects;  // positions in the batch
  std::vector<State> start(n);
  for (std::size_t i = 0; i < n; ++i) {
    const int s = pending_frames_[i].stream;
    Stream& st = streams_[static_cast<std::size_t>(s)];
    start[i] = requests_[i].start;
    const State before = st.state;  // the start without the motion prediction
    TrackedFrame& t = out[i];
    t.state = st.state = results[i].state;
    // A numeric fault: the stream restarts where the last frame left it.
    if (!is_usable(st.state)) st.state = before;
    const SfiMatch m = match_of(results[i].stats, pixels);
    t.valid_fraction = m.valid_fraction;
    t.normalized_residual = m.normalized_residual;
    // A relocated frame is not compared with the baseline: the face may have changed.
    const RegionBaseline& baseline = relocated_[i] ? unseen_regions() : st.regions;
    RegionBaseline correlations = match_regions(results[i].stats, options_.regions, baseline, t, st.seen);
    // A region this frame's state sees at a grazing angle holds a smeared
    // view of what x_ref saw squarely: a mismatching frame is judged again
    // without such regions, their visibility worked out only then.
    if (t.mismatched_regions > 0 && options_.regions.min_current_visibility > 0)
      correlations = match_regions(results[i].stats, options_.regions, baseline, t, st.seen,
                                   (*pose_visibility_)(st.geometry, t.state));
    judge(s, t, relocated_[i]);
    t.relocated = relocated_[i] || redetected_[i];
    const bool in_place = t.success && !relocated_[i];
    // A redetected frame's start is the detection; its motion is from the
    // relocated frame before it, whose result was trusted.
    const State& previous = redetected_[i] ? st.redetected_from : before;
    st.motion.setZero();
    if (in_place && (st.tracked_in_place || redetected_[i]))
      st.motion.head<kPoseSize>() = st.state.head<kPoseSize>() - previous.head<kPoseSize>();
    st.tracked_in_place = in_place;
    st.redetect = t.success && relocated_[i];
    // Eq. 11 only from frames we trust, and whose every region still matches
    // well: a lost frame would teach x_ref the background, a partly covered one the occluder.
    st.trusted = t.success && t.worst_update_correlation >= options_.regions.min_update_correlation;
    // Kept through a loss: the frames under an occluder are judged against
    // the regions' level before it.
    if (st.trusted) follow_regions(correlations, options_.regions, st.regions);
    // Only where the face is all there: the new x_ref is this frame's.
    constexpr float kWholeFace = 0.95f;
    if (in_place && t.valid_fraction >= kWholeFace && sees_more_squarely(st)) {
      retrain_at(s, st.state, pending_frames_[i].grey);
      t.retrained = true;
    }
    // Found in place and still unlike the reference as a whole (a cut, new
    // light): maybe the face has changed. Not asked of the regions: another
    // face in other light matched 2 of 4 of them (LossRecovery's cut);
    // retrain_changed tells an occluder by the SFIs it leaves matching.
    if (relocated_[i] && t.loss == LossReason::kResidual && t.normalized_residual > options_.recovery.retrain_residual)
      suspects.push_back(static_cast<int>(i));
    else
      st.mismatched_run = st.uniform_run = 0;
  }
  retrain_changed(suspects, start, out);
  install_finished();
  return out;
}

MultiTracker::SfiMatch MultiTracker::match_of(const ResidualStats& st, float pixels) {
  SfiMatch m;
  m.valid_fraction = static_cast<float>(st.valid) / pixels;
  if (st.valid < 2) return m;
  const double mean = st.reference_sum / st.valid;
  const double variance = std::max(st.reference_sq / st.valid - mean * mean, 1e-12);
  m.normalized_residual = static_cast<float>(std::sqrt(st.residual_sq / st.valid / variance));
  return m;
}

std::vector<MultiTracker::SfiMatch> MultiTracker::match_references(SfiKind sfi, std::span<const int> which) {
  compute_maps(sfi, which);
  std::vector<ResidualStats> stats(which.size());
  backend_streams_.clear();
  for (int s : which) backend_streams_.push_back(streams_[static_cast<std::size_t>(s)].backend_index);
  backend_->residual_stats(sfi, backend_streams_, map_pointers_, stats);
  const auto pixels = static_cast<float>((*layouts_)[sfi].pixel_count());
  std::vector<SfiMatch> out(streams_.size());
  for (size_t i = 0; i < which.size(); ++i) out[which[i]] = match_of(stats[i], pixels);
  return out;
}

bool MultiTracker::sees_more_squarely(const Stream& st) const {
  const float oblique = options_.regions.min_training_visibility, square = options_.regions.reanchor_visibility;
  if (square <= 0 || *std::min_element(st.seen.begin(), st.seen.end()) >= oblique) return false;
  const RegionVisibility now = (*pose_visibility_)(st.geometry, st.state);
  return *std::min_element(now.begin(), now.end()) >= square;
}

void MultiTracker::retrain_at(int s, const State& b0, const cv::Mat& grey) {
  Stream& st = stream(s);
  start_training(s, b0, grey);
  st.state = st.last_good = b0;
  st.lost_run = st.mismatched_run = st.uniform_run = 0;
  st.trusted = false;  // the new reference is this frame's own
  st.motion.setZero();
  st.tracked_in_place = false;
  st.regions = unseen_regions();
  ++st.retrains;
}

void MultiTracker::judge(int s, TrackedFrame& t, bool relocated) {
  Stream& st = streams_[s];
  t.loss = assess_frame(t, options_, st.camera, st.frame_size, st.rest_depth);
  // After a loss of the whole face (a cut: every region mismatched), a
  // relocated face that matches region by region but not as a whole (another
  // face correlates with the reference but differs from it) is not trusted
  // yet: it may need retraining (collect()). Not after an occluder: light
  // alone keeps the whole residual above 1.
  if (relocated && st.whole_face_lost && t.loss == LossReason::kNone &&
      t.normalized_residual > options_.recovery.retrain_residual)
    t.loss = LossReason::kResidual;
  t.success = t.loss == LossReason::kNone;
  t.confidence = std::clamp(1.0f - t.normalized_residual / std::sqrt(2.0f), 0.0f, 1.0f);
  if (t.success) {
    st.last_good = st.state;
    st.lost_run = 0;
  } else {
    t.confidence *= 0.5f;
    if (st.lost_run == 0)
      st.whole_face_lost = (t.judged_regions > 0 && t.mismatched_regions == t.judged_regions) ||
                           !(t.normalized_residual <= options_.lost_residual);
    ++st.lost_run;
  }
}

void MultiTracker::retrain_changed(std::vector<int> suspects, std::span<const State> start,
                                   std::span<TrackedFrame> out) {
  // An occluder spoils part of the face, a change of face or light all of it:
  // only a stream whose every SFI mismatches is retrained, or it would learn
  // the occluder.
  for (SfiKind sfi : used_sfis_) {
    if (sfi == SfiKind::kPose || suspects.empty()) continue;
    std::vector<int> which;
    for (int i : suspects) which.push_back(pending_frames_[static_cast<std::size_t>(i)].stream);
    const std::vector<SfiMatch> matches = match_references(sfi, which);
    std::vector<int> still;
    for (int i : suspects) {
      const int s = pending_frames_[static_cast<std::size_t>(i)].stream;
      if (matches[s].normalized_residual > options_.recovery.retrain_residual)
        still.push_back(i);
      else
        streams_[s].mismatched_run = streams_[s].uniform_run = 0;
    }
    suspects = std::move(still);
  }
  for (int i : suspects) {
    const int s = pending_frames_[static_cast<std::size_t>(i)].stream;
    Stream& st = streams_[s];
    // Partly matching regions are an occluder's mark (RecoveryOptions::retrain_after_partial).
    const TrackedFrame& t = out[i];
    const bool partial = t.worst_region_correlation < options_.regions.covered_correlation &&
                         t.mismatched_regions < t.judged_regions;
    ++st.mismatched_run;
    st.uniform_run = partial ? 0 : st.uniform_run + 1;
    if (st.uniform_run < options_.recovery.retrain_after &&
        st.mismatched_run < options_.recovery.retrain_after_partial)
      continue;
    // Trained beside the tracking of the others; the stream sits out until
    // its new model is in (install()), and then starts from here.
    retrain_at(s, start[i], pending_frames_[static_cast<std::size_t>(i)].grey);
    out[i].retrained = true;
  }
}

}  // namespace face
