#include "detect/detector_choice.h"

#include "detect/detector_files.h"
#include "detect/haar_detector.h"
#ifdef CCA_HAVE_DLIB
#include "detect/dlib_detector.h"
#endif

#include <stdexcept>

namespace face {
namespace {

constexpr const char* kNoDlib =
    "this build has no dlib face detector (install libdlib-dev and libdlib-data, then reconfigure; CMake option "
    "CCA_WITH_DLIB)";

std::unique_ptr<FaceDetector> make_dlib([[maybe_unused]] int upsample) {
#ifdef CCA_HAVE_DLIB
  return std::make_unique<DlibDetector>(locate_shape_predictor(), DlibDetectorOptions{upsample});
#else
  throw std::runtime_error(kNoDlib);
#endif
}

}  // namespace

DetectorKind parse_detector_kind(std::string_view name) {
  if (name == "auto") return DetectorKind::kAuto;
  if (name == "dlib") return DetectorKind::kDlib;
  if (name == "haar") return DetectorKind::kHaar;
  throw std::invalid_argument("unknown face detector '" + std::string(name) + "' (auto, dlib or haar)");
}

bool dlib_built_in() {
#ifdef CCA_HAVE_DLIB
  return true;
#else
  return false;
#endif
}

DetectorChoice make_detector(DetectorKind kind, int dlib_upsample) {
  if (kind == DetectorKind::kDlib) return {make_dlib(dlib_upsample), ""};
  if (kind == DetectorKind::kHaar) return {std::make_unique<HaarDetector>(locate_haar_cascade()), ""};
  std::string why;
  if (dlib_built_in()) {
    try {
      return {make_dlib(dlib_upsample), ""};
    } catch (const std::runtime_error& e) {
      why = e.what();
    }
  } else {
    why = kNoDlib;
  }
  try {
    return {std::make_unique<HaarDetector>(locate_haar_cascade()), "dlib not used: " + why};
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string("no face detector available: ") + e.what() + "; and " + why);
  }
}

}  // namespace face
