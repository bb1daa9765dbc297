#pragma once
// OpenCV's frontal-face Haar cascade (Debian opencv-data): a box, no
// landmarks. The fallback when dlib is not built in or its predictor is not
// installed; detect/box_pose.h places a frontal Candide face in the box.

#include "detect/face_detector.h"

#include <opencv2/objdetect.hpp>

#include <filesystem>

namespace face {

struct HaarDetectorOptions {
  double scale_step = 1.1;  // image pyramid ratio: smaller finds more, slower
  int min_neighbors = 5;    // overlapping hits a face needs: fewer gives more false faces
  int min_face_px = 40;     // smallest face searched for
};

class HaarDetector final : public FaceDetector {
 public:
  // Throws std::runtime_error naming the file when the cascade cannot be loaded.
  explicit HaarDetector(const std::filesystem::path& cascade, const HaarDetectorOptions& options = {});

  std::string_view name() const override { return "haar"; }
  std::vector<FaceDetection> detect_all(const cv::Mat& grey) override;

 private:
  cv::CascadeClassifier cascade_;
  HaarDetectorOptions options_;
};

}  // namespace face
