#pragma once
// --init auto, and re-initialization after the tracker loses the face: detect
// the face in a frame and fit the Candide model to it. With landmarks (dlib)
// the 68 points go through resolve_init's landmarks68 fit (pose, shape and
// animation units, init/landmark_map.h); with a box only (Haar) a frontal,
// neutral face is placed in the box (detect/box_pose.h).

#include "detect/detector_choice.h"
#include "detect/face_detector.h"
#include "io/init_json.h"
#include "model/candide_model.h"
#include "init/init_fit.h"
#include "init/landmark_sequence_fit.h"

#include <opencv2/core.hpp>

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace face {

struct AutoInitOptions {
  DetectorKind detector = DetectorKind::kAuto;  // see make_detector
  int dlib_upsample = 0;    // frame doublings before dlib's detector: 0 finds faces from ~80 px wide
  float max_fit_rms = 0.1f;  // of the box width: a worse landmark fit is not taken for a face

  void Check() const;  // throws std::invalid_argument with a one-line reason
};

struct AutoInit {
  InitialFace face;
  FaceDetection detection;
  std::string_view detector;  // the name of the detector that found it
  double detect_ms = 0;       // detection (and landmarks) time
  double fit_ms = 0;          // model fit time
};

class AutoInitializer {
 public:
  // Loads the detector's models once. `model` must outlive this object.
  // Throws std::runtime_error when the chosen detector is not available.
  AutoInitializer(const CandideModel& model, const AutoInitOptions& options = {});
  // With a detector of the caller's own (tests, other detectors).
  AutoInitializer(const CandideModel& model, std::unique_ptr<FaceDetector> detector,
                  float max_fit_rms = AutoInitOptions{}.max_fit_rms);

  // The face in `frame` (BGR or grey), or nullopt when none is found or its
  // detection cannot be fitted (why_not() then says which). `known` holds what
  // is already known and kept as it is: the camera (else the contract's
  // default for the frame), the person's shape units, animation units. Its
  // pose and 2-D points are ignored.
  std::optional<AutoInit> initialize(const cv::Mat& frame, const InitSpec& known = {});
  // Every face in `frame` that the detector finds and the model fits, the
  // largest first (why_not() says why a detection was left out, or that
  // there was none).
  std::vector<AutoInit> initialize_all(const cv::Mat& frame, const InitSpec& known = {});
  // The model fitted to a detection in `frame` (found here or by the caller).
  std::optional<AutoInit> fit(const cv::Mat& frame, FaceDetection detection, const InitSpec& known = {});

  // The face in frames[0], with the shape fitted to the landmarks of all of
  // `frames` (the first frames of one video; init/landmark_sequence_fit.h).
  // Frames where the detector finds no face, or landmarks that fit badly
  // alone, are left out. Without landmarks (Haar) or with one frame it is
  // initialize(frames[0]). The camera is the contract's default for the frame.
  std::optional<AutoInit> initialize_sequence(std::span<const cv::Mat> frames,
                                              const LandmarkSequenceFitOptions& options = {});
  // Every face in frames[0] (initialize_all), each with its shape fitted to
  // its own landmarks over all of `frames`: a later frame's face is the one
  // whose box centre lies nearest (within half a box width) to the face's
  // box in frames[0], each taken once. Faces left to right.
  std::vector<AutoInit> initialize_sequence_all(std::span<const cv::Mat> frames,
                                                const LandmarkSequenceFitOptions& options = {});
  // Frames of the last initialize_sequence that were used.
  int frames_used() const { return frames_used_; }

  const FaceDetector& detector() const { return *detector_; }
  // The detector's faces in `frame` (BGR or grey), largest first, not fitted.
  std::vector<FaceDetection> detect_all(const cv::Mat& frame);
  // Why kAuto did not get dlib (empty when it did, or another kind was asked for).
  const std::string& note() const { return note_; }
  // Why the last initialize() returned nullopt.
  const std::string& why_not() const { return why_not_; }

 private:
  const CandideModel* model_;
  std::unique_ptr<FaceDetector> detector_;
  std::string note_, why_not_;
  float max_fit_rms_;
  int frames_used_ = 0;
};

}  // namespace face
