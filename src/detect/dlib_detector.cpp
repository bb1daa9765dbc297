#include "detect/dlib_detector.h"

#include <dlib/image_processing.h>
#include <dlib/image_processing/frontal_face_detector.h>
#include <dlib/image_transforms.h>
#include <dlib/opencv/cv_image.h>

#include <algorithm>
#include <stdexcept>

namespace face {

struct DlibDetector::Models {
  dlib::frontal_face_detector detector = dlib::get_frontal_face_detector();
  dlib::shape_predictor predictor;
};

DlibDetector::DlibDetector(const std::filesystem::path& shape_predictor, const DlibDetectorOptions& options)
    : models_(std::make_unique<Models>()), options_(options) {
  if (options.upsample < 0 || options.upsample > 3) throw std::invalid_argument("dlib upsample must be 0 to 3");
  try {
    dlib::deserialize(shape_predictor.string()) >> models_->predictor;
  } catch (const std::exception& e) {
    throw std::runtime_error("cannot read dlib's shape predictor '" + shape_predictor.string() + "': " + e.what());
  }
  if (models_->predictor.num_parts() != 68)
    throw std::runtime_error("dlib's shape predictor '" + shape_predictor.string() + "' has " +
                             std::to_string(models_->predictor.num_parts()) + " landmarks, not 68");
}

DlibDetector::~DlibDetector() = default;
DlibDetector::DlibDetector(DlibDetector&&) noexcept = default;
DlibDetector& DlibDetector::operator=(DlibDetector&&) noexcept = default;

std::optional<FaceDetection> DlibDetector::detect(const cv::Mat& grey) {
  if (grey.empty() || grey.type() != CV_8UC1) throw std::invalid_argument("DlibDetector::detect wants a CV_8U frame");
  const dlib::cv_image<unsigned char> image(grey);
  std::vector<dlib::rectangle> faces;
  if (options_.upsample == 0) {
    faces = models_->detector(image);
  } else {
    dlib::array2d<unsigned char> larger;
    dlib::assign_image(larger, image);
    for (int k = 0; k < options_.upsample; ++k) dlib::pyramid_up(larger);
    faces = models_->detector(larger);
    const dlib::pyramid_down<2> pyramid;  // the one pyramid_up inverts
    for (auto& r : faces) r = pyramid.rect_down(r, static_cast<unsigned>(options_.upsample));
  }
  if (faces.empty()) return std::nullopt;
  const dlib::rectangle largest =
      *std::max_element(faces.begin(), faces.end(), [](const auto& a, const auto& b) { return a.area() < b.area(); });
  const dlib::full_object_detection shape = models_->predictor(image, largest);
  FaceDetection out;
  out.box = cv::Rect(static_cast<int>(largest.left()), static_cast<int>(largest.top()),
                     static_cast<int>(largest.width()), static_cast<int>(largest.height()));
  std::vector<Eigen::Vector2f> points(shape.num_parts());
  for (unsigned long k = 0; k < shape.num_parts(); ++k)
    points[k] = {static_cast<float>(shape.part(k).x()), static_cast<float>(shape.part(k).y())};
  out.landmarks68 = std::move(points);
  return out;
}

}  // namespace face
