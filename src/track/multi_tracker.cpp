#include "track/multi_tracker.h"

#include "track/loss_check.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace face {
namespace {

void check_start(const State& b0) {
  if (!is_usable(b0)) throw std::invalid_argument("the initial state must be finite with tz > 0");
}

}  // namespace

MultiTracker::MultiTracker(const TrackerOptions& options, std::unique_ptr<TrackingBackend> backend,
                           std::shared_ptr<const SfiLayouts> layouts)
    : options_(options), backend_(std::move(backend)), layouts_(std::move(layouts)) {
  options_.Check();
  if (!backend_ || !layouts_) throw std::invalid_argument("the multi-stream tracker needs a backend and SFI layouts");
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
  const int index = backend_->add_stream(face, geometry, camera, frame_size);
  if (index != stream_count()) throw std::logic_error("backend stream numbering disagrees with the tracker's");
  Stream stream{geometry, camera, b0, face.training_seconds, frame_size, b0[kTz], b0};
  streams_.push_back(std::move(stream));
  return index;
}

void MultiTracker::compute_maps(SfiKind sfi, std::span<const int> which) {
  maps_.resize(streams_.size());
  map_pointers_.clear();
  for (int s : which) {
    patch_maps_at(streams_[s].geometry, streams_[s].camera, streams_[s].state, (*layouts_)[sfi], maps_[s]);
    map_pointers_.push_back(&maps_[s]);
  }
}

std::vector<bool> MultiTracker::choose_starts(std::span<const cv::Mat> greys) {
  std::vector<bool> relocated(streams_.size(), false);
  for (size_t s = 0; s < streams_.size(); ++s) {
    Stream& st = streams_[s];
    if (st.lost_run == 0) continue;
    // Where the last frames left the state is not to be trusted: an occluder
    // or a cut drags it anywhere.
    st.state = st.last_good;
    if (relocator_ && (st.lost_run - 1) % options_.recovery.relocate_every == 0) {
      if (const std::optional<State> found = relocator_(static_cast<int>(s), greys[s])) {
        st.state = clamp_animation(*found);
        relocated[s] = true;
      }
    }
  }
  return relocated;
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
  for (std::size_t s = 0; s < streams_.size(); ++s) {
    if (greys[s].size() != streams_[s].frame_size)
      throw std::invalid_argument("stream " + std::to_string(s) + "'s frame changed size from " +
                                  std::to_string(streams_[s].frame_size.width) + "×" +
                                  std::to_string(streams_[s].frame_size.height) + " to " +
                                  std::to_string(greys[s].cols) + "×" + std::to_string(greys[s].rows));
    backend_->set_frame(static_cast<int>(s), greys[s]);
  }
  pending_greys_.assign(greys.begin(), greys.end());
  relocated_ = choose_starts(greys);
  requests_.resize(streams_.size());
  for (std::size_t s = 0; s < streams_.size(); ++s) {
    requests_[s].stream = static_cast<int>(s);
    requests_[s].start = streams_[s].state;
    requests_[s].commit_reference = streams_[s].trusted;
  }
  backend_->submit(requests_, {options_.iterations, options_.alpha});
  pending_ = true;
}

std::vector<TrackedFrame> MultiTracker::collect() {
  if (!pending_) throw std::logic_error("MultiTracker::collect without submitted frames");
  pending_ = false;
  const std::span<const FrameResult> results = backend_->collect();
  const auto pixels = static_cast<float>((*layouts_)[SfiKind::kPose].pixel_count());
  std::vector<TrackedFrame> out(streams_.size());
  std::vector<int> suspects;
  std::vector<State> start(streams_.size());
  for (std::size_t i = 0; i < streams_.size(); ++i) {
    const int s = static_cast<int>(i);
    Stream& st = streams_[i];
    start[i] = requests_[i].start;
    TrackedFrame& t = out[i];
    t.state = st.state = results[i].state;
    // A numeric fault: the stream restarts where this frame started.
    if (!is_usable(st.state)) st.state = start[i];
    const SfiMatch m = match_of(results[i].stats, pixels);
    t.valid_fraction = m.valid_fraction;
    t.normalized_residual = m.normalized_residual;
    judge(s, t, relocated_[i]);
    // Eq. 11 only from frames we trust: a lost frame would teach x_ref the background.
    st.trusted = t.success;
    // Found in place and still unlike the reference: maybe the face has changed.
    if (relocated_[i] && t.loss == LossReason::kResidual && t.normalized_residual > options_.recovery.retrain_residual)
      suspects.push_back(s);
    else
      st.mismatched_run = 0;
  }
  retrain_changed(suspects, start, pending_greys_, out);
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
  backend_->residual_stats(sfi, which, map_pointers_, stats);
  const auto pixels = static_cast<float>((*layouts_)[sfi].pixel_count());
  std::vector<SfiMatch> out(streams_.size());
  for (size_t i = 0; i < which.size(); ++i) out[which[i]] = match_of(stats[i], pixels);
  return out;
}

void MultiTracker::judge(int s, TrackedFrame& t, bool relocated) {
  Stream& st = streams_[s];
  t.relocated = relocated;
  t.loss = assess_frame(t, options_, st.camera, st.frame_size, st.rest_depth);
  t.success = t.loss == LossReason::kNone;
  t.confidence = std::clamp(1.0f - t.normalized_residual / std::sqrt(2.0f), 0.0f, 1.0f);
  if (t.success) {
    st.last_good = st.state;
    st.lost_run = 0;
  } else {
    t.confidence *= 0.5f;
    ++st.lost_run;
  }
}

void MultiTracker::retrain_changed(std::vector<int> suspects, std::span<const State> start,
                                   std::span<const cv::Mat> greys, std::span<TrackedFrame> out) {
  // An occluder spoils part of the face, a change of face or light all of it:
  // only a stream whose every SFI mismatches is retrained, or it would learn
  // the occluder.
  for (SfiKind sfi : used_sfis_) {
    if (sfi == SfiKind::kPose || suspects.empty()) continue;
    const std::vector<SfiMatch> matches = match_references(sfi, suspects);
    std::vector<int> still;
    for (int s : suspects) {
      if (matches[s].normalized_residual > options_.recovery.retrain_residual)
        still.push_back(s);
      else
        streams_[s].mismatched_run = 0;
    }
    suspects = std::move(still);
  }
  for (int s : suspects) {
    Stream& st = streams_[s];
    if (++st.mismatched_run < options_.recovery.retrain_after) continue;
    backend_->replace_stream(s, train_face(st.geometry, st.camera, start[s], greys[s], options_, *layouts_));
    st.state = st.last_good = start[s];
    st.lost_run = st.mismatched_run = 0;
    st.trusted = false;  // the new reference is this frame's own
    ++st.retrains;
    out[s].retrained = true;
  }
}

}  // namespace face
