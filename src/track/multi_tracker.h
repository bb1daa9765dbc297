#pragma once
// N independent face trackers advanced together, one frame per stream per
// call, over one backend: each iteration stage is one backend call for all
// streams, so a GPU backend covers every stream with one submit. The host
// does the per-vertex work (posing meshes, patch maps, state updates).

#include "backend/tracking_backend.h"
#include "track/tracked_frame.h"
#include "track/trained_face.h"

#include <memory>
#include <span>
#include <vector>

namespace face {

class MultiTracker {
 public:
  MultiTracker(const TrackerOptions& options, std::unique_ptr<TrackingBackend> backend,
               std::shared_ptr<const SfiLayouts> layouts);

  // Trains on the stream's first frame (8-bit grey) at b0; returns its index.
  int add_stream(const FaceGeometry& geometry, const Camera& camera, const State& b0, const cv::Mat& first_grey);

  // greys[s] is stream s's next frame; every stream advances.
  std::vector<TrackedFrame> track(std::span<const cv::Mat> greys);

  int stream_count() const { return static_cast<int>(streams_.size()); }
  const State& state(int s) const { return streams_.at(s).state; }
  const FaceGeometry& geometry(int s) const { return streams_.at(s).geometry; }
  const Camera& camera(int s) const { return streams_.at(s).camera; }
  double training_seconds(int s) const { return streams_.at(s).training_seconds; }
  const TrackerOptions& options() const { return options_; }
  TrackingBackend& backend() { return *backend_; }

 private:
  struct Stream {
    FaceGeometry geometry;
    Camera camera;
    State state;
    double training_seconds;
  };
  // Patch maps of `sfi` for every stream in `which` at its current state.
  void compute_maps(SfiKind sfi, std::span<const int> which);

  TrackerOptions options_;
  std::unique_ptr<TrackingBackend> backend_;
  std::shared_ptr<const SfiLayouts> layouts_;
  std::vector<StageSpec> stages_;
  std::vector<std::vector<int>> stage_params_;
  std::vector<Stream> streams_;
  std::vector<PatchMaps> maps_;
  std::vector<const PatchMaps*> map_pointers_;
};

}  // namespace face
