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

std::vector<FaceDetection> DlibDetector::detect_all(const cv::Mat& grey) {
  if (grey.empty() || grey.type() != CV_8UC1) throw std::invalid_argument("DlibDetector::detect_all wants a CV_8U frame");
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
  std::stable_sort(faces.begin(), faces.end(), [](const auto& a, const auto& b) { return a.area() > b.area(); });
  std::vector<FaceDetection> out;
  out.reserve(faces.size());
  for (const dlib::rectangle& face : faces) {
    const dlib::full_object_detection shape = models_->predictor(image, face);
    FaceDetection& d = out.emplace_back();
    d.box = cv::Rect(static_cast<int>(face.left()), static_cast<int>(face.top()), static_cast<int>(face.width()),
                     static_cast<int>(face.height()));
    std::vector<Eigen::Vector2f> points(shape.num_parts());
    for (unsigned long k = 0; k < shape.num_parts(); ++k)
      points[k] = {static_cast<float>(shape.part(k).x()), static_cast<float>(shape.part(k).y())};
    d.landmarks68 = std::move(points);
  }
  return out;
}

}  // namespace face
