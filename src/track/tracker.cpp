#include "track/tracker.h"

#include "backend/cpu_backend.h"

namespace face {
Tracker::Tracker(const FaceGeometry& geometry, const Camera& camera, const State& b0, const cv::Mat& first_grey,
                 const TrackerOptions& options, std::shared_ptr<const SfiLayouts> layouts,
                 std::unique_ptr<TrackingBackend> backend)
    : Tracker(geometry, camera, b0, first_grey, options, layouts ? layouts : SfiLayouts::build(geometry.model()),
              std::move(backend), 0) {}

Tracker::Tracker(const FaceGeometry& geometry, const Camera& camera, const State& b0, const cv::Mat& first_grey,
                 const TrackerOptions& options, const std::shared_ptr<const SfiLayouts>& layouts,
                 std::unique_ptr<TrackingBackend> backend, int)
    : tracker_(options, backend ? std::move(backend) : std::make_unique<CpuBackend>(layouts), layouts) {
  tracker_.add_stream(geometry, camera, b0, first_grey);
}

TrackedFrame Tracker::track(const cv::Mat& grey) { return tracker_.track(std::span<const cv::Mat>(&grey, 1)).front(); }

}  // namespace face
