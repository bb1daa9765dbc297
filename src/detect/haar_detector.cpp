#include "detect/haar_detector.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <stdexcept>

namespace face {

HaarDetector::HaarDetector(const std::filesystem::path& cascade, const HaarDetectorOptions& options)
    : options_(options) {
  if (!(options.scale_step > 1.0) || options.min_neighbors < 1 || options.min_face_px < 16)
    throw std::invalid_argument("Haar options: scale_step > 1, min_neighbors >= 1, min_face_px >= 16");
  if (!cascade_.load(cascade.string()))
    throw std::runtime_error("cannot load the Haar cascade '" + cascade.string() + "'");
}

std::vector<FaceDetection> HaarDetector::detect_all(const cv::Mat& grey) {
  if (grey.empty() || grey.type() != CV_8UC1) throw std::invalid_argument("HaarDetector::detect_all wants a CV_8U frame");
  cv::Mat equalized;
  cv::equalizeHist(grey, equalized);
  std::vector<cv::Rect> faces;
  cascade_.detectMultiScale(equalized, faces, options_.scale_step, options_.min_neighbors, 0,
                            cv::Size(options_.min_face_px, options_.min_face_px));
  std::stable_sort(faces.begin(), faces.end(), [](const auto& a, const auto& b) { return a.area() > b.area(); });
  std::vector<FaceDetection> out(faces.size());
  for (std::size_t i = 0; i < faces.size(); ++i) out[i].box = faces[i];
  return out;
}

}  // namespace face
