#pragma once
// What a face detector gives: the face's box in the image and, from detectors
// that have a landmark model, the 68 iBUG 300-W landmarks (0-based order, as
// INIT.json's landmarks68 and init/landmark_map.h). Pixel coordinates follow
// geometry/camera.h (pixel centres at integers).

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <optional>
#include <string_view>
#include <vector>

namespace face {

struct FaceDetection {
  cv::Rect box;                                             // the detector's own box (each has its own framing)
  std::optional<std::vector<Eigen::Vector2f>> landmarks68;  // when the detector gives them
};

class FaceDetector {
 public:
  virtual ~FaceDetector() = default;
  virtual std::string_view name() const = 0;
  // `grey` is CV_8U. Every face found, largest first (none: empty); never
  // throws for a frame without a face.
  virtual std::vector<FaceDetection> detect_all(const cv::Mat& grey) = 0;
  // The largest face found, or nullopt when there is none.
  std::optional<FaceDetection> detect(const cv::Mat& grey) {
    std::vector<FaceDetection> all = detect_all(grey);
    if (all.empty()) return std::nullopt;
    return std::move(all.front());
  }
};

}  // namespace face
