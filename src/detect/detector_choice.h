#pragma once
// Which face detector --init auto (and re-initialization) uses. dlib is
// preferred: it gives 68 landmarks, so pose, shape and expression are fitted;
// the Haar cascade gives a box, from which only a frontal pose is placed.

#include "detect/face_detector.h"

#include <memory>
#include <string>
#include <string_view>

namespace face {

enum class DetectorKind { kAuto, kDlib, kHaar };

// "auto", "dlib" or "haar"; throws std::invalid_argument otherwise.
DetectorKind parse_detector_kind(std::string_view name);

// Whether this build has the dlib detector (CMake found dlib: CCA_WITH_DLIB).
bool dlib_built_in();

struct DetectorChoice {
  std::unique_ptr<FaceDetector> detector;
  std::string note;  // why kAuto fell back to Haar; empty otherwise
};

// kAuto: dlib when built in and its predictor is installed, else Haar.
// kDlib, kHaar: that detector. Throws std::runtime_error naming what is
// missing (dlib not built in, predictor or cascade file not found).
// `dlib_upsample`: see DlibDetectorOptions.
DetectorChoice make_detector(DetectorKind kind, int dlib_upsample = 0);

}  // namespace face
