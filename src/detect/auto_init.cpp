#include "detect/auto_init.h"

#include "detect/box_pose.h"
#include "io/video.h"
#include "model/face_geometry.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>

namespace face {
namespace {

double milliseconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

void AutoInitOptions::Check() const {
  if (dlib_upsample < 0 || dlib_upsample > 3) throw std::invalid_argument("dlib upsampling must be 0 to 3");
  if (!(max_fit_rms > 0.0f)) throw std::invalid_argument("the largest landmark fit rms must be positive");
}

AutoInitializer::AutoInitializer(const CandideModel& model, const AutoInitOptions& options) : model_(&model) {
  options.Check();
  DetectorChoice choice = make_detector(options.detector, options.dlib_upsample);
  detector_ = std::move(choice.detector);
  note_ = std::move(choice.note);
  max_fit_rms_ = options.max_fit_rms;
}

AutoInitializer::AutoInitializer(const CandideModel& model, std::unique_ptr<FaceDetector> detector, float max_fit_rms)
    : model_(&model), detector_(std::move(detector)), max_fit_rms_(max_fit_rms) {
  if (!detector_) throw std::invalid_argument("AutoInitializer needs a detector");
}

std::optional<AutoInit> AutoInitializer::initialize(const cv::Mat& frame, const InitSpec& known) {
  why_not_.clear();
  const auto start = std::chrono::steady_clock::now();
  std::optional<FaceDetection> detection = detector_->detect(to_grey(frame));
  const double detect_ms = milliseconds_since(start);
  if (!detection) {
    why_not_ = std::string(detector_->name()) + " found no face";
    return std::nullopt;
  }
  std::optional<AutoInit> out = fit(frame, std::move(*detection), known);
  if (out) out->detect_ms = detect_ms;
  return out;
}

std::vector<AutoInit> AutoInitializer::initialize_all(const cv::Mat& frame, const InitSpec& known) {
  why_not_.clear();
  const auto start = std::chrono::steady_clock::now();
  std::vector<FaceDetection> detections = detector_->detect_all(to_grey(frame));
  const double detect_ms = milliseconds_since(start);
  std::vector<AutoInit> out;
  for (FaceDetection& detection : detections)
    if (std::optional<AutoInit> fitted = fit(frame, std::move(detection), known)) {
      fitted->detect_ms = detect_ms;
      out.push_back(std::move(*fitted));
    }
  if (detections.empty()) why_not_ = std::string(detector_->name()) + " found no face";
  return out;
}

std::vector<FaceDetection> AutoInitializer::detect_all(const cv::Mat& frame) { return detector_->detect_all(to_grey(frame)); }

std::optional<AutoInit> AutoInitializer::fit(const cv::Mat& frame, FaceDetection detection, const InitSpec& known) {
  InitSpec spec = known;
  spec.pose.reset();
  spec.vertices_2d.reset();
  spec.landmarks68 = detection.landmarks68;
  if (!spec.camera) spec.camera = Camera::default_for(frame.cols, frame.rows);
  if (!spec.landmarks68) {
    const FaceGeometry geometry(*model_, spec.shape_units.value_or(std::vector<float>{}));
    spec.pose = pose_from_box(detection.box, kHaarFraming, geometry.face_width(), *spec.camera);
  }
  const auto fit_start = std::chrono::steady_clock::now();
  AutoInit out;
  try {
    out.face = resolve_init(spec, *model_, frame.size());
  } catch (const std::invalid_argument& e) {
    why_not_ = std::string(detector_->name()) + " found a face that cannot be fitted: " + e.what();
    return std::nullopt;
  }
  const float worst = max_fit_rms_ * static_cast<float>(detection.box.width);
  if (out.face.fit_rms_px > worst) {
    why_not_ = std::string(detector_->name()) + "'s landmarks fit the model badly (rms " +
               std::to_string(out.face.fit_rms_px) + " px)";
    return std::nullopt;
  }
  out.fit_ms = milliseconds_since(fit_start);
  out.detection = std::move(detection);
  out.detector = detector_->name();
  return out;
}

std::vector<AutoInit> AutoInitializer::initialize_sequence_all(std::span<const cv::Mat> frames,
                                                              const LandmarkSequenceFitOptions& options) {
  if (frames.empty()) throw std::invalid_argument("initialize_sequence_all needs at least one frame");
  std::vector<AutoInit> faces = initialize_all(frames[0]);
  std::sort(faces.begin(), faces.end(), [](const AutoInit& a, const AutoInit& b) { return a.detection.box.x < b.detection.box.x; });
  if (frames.size() == 1 || faces.empty() || !faces[0].detection.landmarks68) return faces;
  auto centre = [](const cv::Rect& r) { return (cv::Point2f(r.tl()) + cv::Point2f(r.br())) * 0.5f; };
  std::vector<std::vector<std::optional<std::vector<Eigen::Vector2f>>>> landmarks(faces.size());
  for (std::size_t f = 0; f < faces.size(); ++f) {
    landmarks[f].resize(frames.size());
    landmarks[f][0] = faces[f].detection.landmarks68;
  }
  for (std::size_t k = 1; k < frames.size(); ++k) {
    std::vector<AutoInit> found = initialize_all(frames[k]);
    std::vector<bool> taken(found.size(), false);
    for (std::size_t f = 0; f < faces.size(); ++f) {
      const cv::Rect& box = faces[f].detection.box;
      int best = -1;
      float nearest = 0.5f * static_cast<float>(box.width);
      for (std::size_t d = 0; d < found.size(); ++d) {
        const float r = static_cast<float>(cv::norm(centre(found[d].detection.box) - centre(box)));
        if (!taken[d] && r <= nearest) nearest = r, best = static_cast<int>(d);
      }
      if (best < 0) continue;
      taken[static_cast<std::size_t>(best)] = true;
      landmarks[f][k] = found[static_cast<std::size_t>(best)].detection.landmarks68;
    }
  }
  std::vector<AutoInit> out;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    try {
      faces[f].face = fit_landmark_sequence(landmarks[f], *model_, Camera::default_for(frames[0].cols, frames[0].rows),
                                            frames[0].size(), options)
                          .face;
      out.push_back(std::move(faces[f]));
    } catch (const std::invalid_argument& e) {
      why_not_ = std::string(detector_->name()) + "'s landmarks of a face over " + std::to_string(frames.size()) +
                 " frames cannot be fitted together: " + e.what();
    }
  }
  return out;
}

std::optional<AutoInit> AutoInitializer::initialize_sequence(std::span<const cv::Mat> frames,
                                                             const LandmarkSequenceFitOptions& options) {
  frames_used_ = 0;
  if (frames.empty()) throw std::invalid_argument("initialize_sequence needs at least one frame");
  std::optional<AutoInit> first = initialize(frames[0]);
  if (!first) return first;
  frames_used_ = 1;
  if (frames.size() == 1 || !first->detection.landmarks68) return first;
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::optional<std::vector<Eigen::Vector2f>>> landmarks(frames.size());
  landmarks[0] = first->detection.landmarks68;
  for (size_t k = 1; k < frames.size(); ++k) {
    // Each frame's landmarks must fit on their own (a wrong face, a bad frame).
    const std::optional<AutoInit> found = initialize(frames[k]);
    if (found && found->detection.landmarks68) landmarks[k] = found->detection.landmarks68;
  }
  first->detect_ms += milliseconds_since(start);
  why_not_.clear();
  const auto fit_start = std::chrono::steady_clock::now();
  try {
    const LandmarkSequenceFit fit =
        fit_landmark_sequence(landmarks, *model_, Camera::default_for(frames[0].cols, frames[0].rows), frames[0].size(),
                              options);
    first->face = fit.face;
    frames_used_ = fit.frames_used;
  } catch (const std::invalid_argument& e) {
    why_not_ = std::string(detector_->name()) + "'s landmarks over " + std::to_string(frames.size()) +
               " frames cannot be fitted together: " + e.what();
    return std::nullopt;
  }
  first->fit_ms += milliseconds_since(fit_start);
  return first;
}

}  // namespace face
