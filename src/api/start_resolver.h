#pragma once
// Turns a public Start into the tracker's InitialFace on a stream's first
// frame, and finds a lost face again (MultiTracker's relocator). The face
// detector, whose models take seconds to load, is loaded on first use and
// shared by every stream of a Tracker.

#include "cca_tracker/options.h"
#include "cca_tracker/start.h"
#include "detect/auto_init.h"
#include "init/init_fit.h"

#include <memory>
#include <optional>

namespace cca_tracker::detail {

class StartResolver {
 public:
  // `model` and `options` must outlive this object.
  StartResolver(const face::CandideModel& model, const Options& options);

  // Throws (std::runtime_error, std::invalid_argument) when it cannot.
  face::InitialFace resolve(const Start& start, const cv::Mat& first_grey);
  // Where `grey` shows the face of the person of `known` (same camera and
  // shape units), or nothing.
  std::optional<face::State> relocate(const cv::Mat& grey, const face::InitialFace& known);

 private:
  face::AutoInitializer& detector();
  void log(const std::string& line) const;

  const face::CandideModel& model_;
  const Options& options_;
  std::unique_ptr<face::AutoInitializer> detector_;
};

}  // namespace cca_tracker::detail
