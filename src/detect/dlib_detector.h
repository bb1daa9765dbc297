#pragma once
// dlib's frontal HOG face detector followed by its 68-landmark shape predictor
// (the iBUG 300-W model shipped by Debian's libdlib-data). Built only when
// CMake finds dlib (CCA_HAVE_DLIB); dlib stays out of this header.

#include "detect/face_detector.h"

#include <filesystem>
#include <memory>

namespace face {

struct DlibDetectorOptions {
  // Times the frame is doubled before detection: the HOG window finds faces
  // down to about 80 pixels wide, 40 after one doubling (at ~4× the time).
  int upsample = 0;
};

class DlibDetector final : public FaceDetector {
 public:
  // Loads the predictor (100 MB: 1.5-5 s here, so keep the object). Throws
  // std::runtime_error naming the file when it cannot be read.
  explicit DlibDetector(const std::filesystem::path& shape_predictor, const DlibDetectorOptions& options = {});
  ~DlibDetector() override;
  DlibDetector(DlibDetector&&) noexcept;
  DlibDetector& operator=(DlibDetector&&) noexcept;

  std::string_view name() const override { return "dlib"; }
  std::vector<FaceDetection> detect_all(const cv::Mat& grey) override;

 private:
  struct Models;
  std::unique_ptr<Models> models_;
  DlibDetectorOptions options_;
};

}  // namespace face
