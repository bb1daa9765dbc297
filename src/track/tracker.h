#pragma once
// The paper's tracker (section 3) for one face: trained on the first frame,
// then one frame at a time. For each stage of the variant, `iterations` times
//   b ← b − (W(g(b), Y_t) − x_ref)·G
// (G maps the residual of a displaced state to its displacement, so the update
// subtracts it), then the reference update x_ref ← α·x_ref + (1−α)·x̂ (eq. 11).
// A one-stream MultiTracker; the backend defaults to the CPU.

#include "track/multi_tracker.h"

namespace face {

class Tracker {
 public:
  // `layouts` may be shared between trackers of the same model (nullptr:
  // built here); `backend` nullptr means the CPU backend.
  Tracker(const FaceGeometry& geometry, const Camera& camera, const State& b0, const cv::Mat& first_grey,
          const TrackerOptions& options, std::shared_ptr<const SfiLayouts> layouts = nullptr,
          std::unique_ptr<TrackingBackend> backend = nullptr);

  TrackedFrame track(const cv::Mat& grey);

  const State& state() const { return tracker_.state(0); }
  const FaceGeometry& geometry() const { return tracker_.geometry(0); }
  const Camera& camera() const { return tracker_.camera(0); }
  double training_seconds() const { return tracker_.training_seconds(0); }
  TrackingBackend& backend() { return tracker_.backend(); }

 private:
  Tracker(const FaceGeometry& geometry, const Camera& camera, const State& b0, const cv::Mat& first_grey,
          const TrackerOptions& options, const std::shared_ptr<const SfiLayouts>& layouts,
          std::unique_ptr<TrackingBackend> backend, int);

  MultiTracker tracker_;
};

}  // namespace face
