#include "track/multi_tracker.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace face {

MultiTracker::MultiTracker(const TrackerOptions& options, std::unique_ptr<TrackingBackend> backend,
                           std::shared_ptr<const SfiLayouts> layouts)
    : options_(options), backend_(std::move(backend)), layouts_(std::move(layouts)) {
  options_.Check();
  if (!backend_ || !layouts_) throw std::invalid_argument("the multi-stream tracker needs a backend and SFI layouts");
  stages_ = variant_stages(options_.variant);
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
  if (!b0.allFinite() || b0[kTz] <= 0.0f) throw std::invalid_argument("the initial state must be finite with tz > 0");
  const TrainedFace face = train_face(geometry, camera, b0, first_grey, options_, *layouts_);
  const int index = backend_->add_stream(face);
  if (index != stream_count()) throw std::logic_error("backend stream numbering disagrees with the tracker's");
  streams_.push_back({geometry, camera, b0, face.training_seconds});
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

std::vector<TrackedFrame> MultiTracker::track(std::span<const cv::Mat> greys) {
  if (greys.size() != streams_.size())
    throw std::invalid_argument("track() got " + std::to_string(greys.size()) + " frames for " +
                                std::to_string(streams_.size()) + " streams");
  std::vector<int> all(streams_.size());
  std::iota(all.begin(), all.end(), 0);
  std::vector<State> before(streams_.size());
  for (int s : all) {
    backend_->set_frame(s, greys[s]);
    before[s] = streams_[s].state;
  }

  std::vector<Eigen::VectorXf> deltas(streams_.size());
  for (size_t stage = 0; stage < stages_.size(); ++stage) {
    const std::vector<int>& params = stage_params_[stage];
    for (int it = 0; it < options_.iterations; ++it) {
      compute_maps(stages_[stage].sfi, all);
      backend_->solve(static_cast<int>(stage), all, map_pointers_, deltas);
      for (int s : all) {
        State& b = streams_[s].state;
        for (size_t k = 0; k < params.size(); ++k) b[params[k]] -= deltas[s][static_cast<Eigen::Index>(k)];
        b = clamp_animation(b);
      }
    }
  }

  std::vector<TrackedFrame> out(streams_.size());
  for (int s : all) {
    const bool sane = streams_[s].state.allFinite() && streams_[s].state[kTz] > 0.0f;
    if (!sane) streams_[s].state = before[s];  // a numeric fault: keep the last good state
    out[s].success = sane;
  }
  std::vector<ResidualStats> stats(streams_.size());
  compute_maps(SfiKind::kPose, all);
  backend_->residual_stats(SfiKind::kPose, all, map_pointers_, stats);
  const int pose_pixels = (*layouts_)[SfiKind::kPose].pixel_count();
  std::vector<int> trusted;
  for (int s : all) {
    TrackedFrame& t = out[s];
    const ResidualStats& st = stats[s];
    t.state = streams_[s].state;
    t.valid_fraction = static_cast<float>(st.valid) / static_cast<float>(pose_pixels);
    if (st.valid >= 2) {
      const double mean = st.reference_sum / st.valid;
      const double variance = std::max(st.reference_sq / st.valid - mean * mean, 1e-12);
      t.normalized_residual = static_cast<float>(std::sqrt(st.residual_sq / st.valid / variance));
    } else {
      t.normalized_residual = INFINITY;
    }
    t.success = t.success && t.normalized_residual <= options_.lost_residual &&
                t.valid_fraction >= options_.min_valid_fraction;
    t.confidence = std::clamp(1.0f - t.normalized_residual / std::sqrt(2.0f), 0.0f, 1.0f);
    if (!t.success) t.confidence *= 0.5f;
    if (t.success) trusted.push_back(s);
  }

  // Eq. 11, only from frames we trust: a lost frame would teach x_ref the background.
  if (options_.alpha < 1.0f && !trusted.empty()) {
    std::vector<SfiKind> used;
    for (const StageSpec& spec : stages_)
      if (std::find(used.begin(), used.end(), spec.sfi) == used.end()) used.push_back(spec.sfi);
    for (SfiKind sfi : used) {
      compute_maps(sfi, trusted);
      backend_->update_reference(sfi, trusted, map_pointers_, options_.alpha);
    }
  }
  return out;
}

}  // namespace face
