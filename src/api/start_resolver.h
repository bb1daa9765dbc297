#pragma once
// Turns a public Start into the tracker's InitialFace on a stream's first
// frame. The face detector, whose models take seconds to load, is
// InitialFaces' (faces/initial_faces.h): loaded on first use and shared by
// every stream of a Tracker, which also finds lost faces again with it.

#include "cca_tracker/options.h"
#include "cca_tracker/start.h"
#include "faces/initial_faces.h"
#include "init/init_fit.h"

#include <vector>

namespace cca_tracker::detail {

class StartResolver {
 public:
  // `model`, `initial` and `options` must outlive this object.
  StartResolver(const face::CandideModel& model, face::InitialFaces& initial, const Options& options);

  // Throws (std::runtime_error, std::invalid_argument) when it cannot.
  face::InitialFace resolve(const Start& start, const cv::Mat& first_grey);
  // The faces of a start that is not automatic: an INIT.json (file or text)
  // may hold several ({"faces": [...]}), the other kinds one.
  std::vector<face::InitialFace> resolve_faces(const Start& start, const cv::Mat& first_grey);

 private:
  void log(const std::string& line) const;

  const face::CandideModel& model_;
  face::InitialFaces& initial_;
  const Options& options_;
  bool told_note_ = false;  // why auto did not get dlib, said once
};

}  // namespace cca_tracker::detail
