#pragma once
// A tool's --init for one video: an INIT.json (resolve_init), or "auto",
// which finds the face in frame 0 with a detector (detect/auto_init.h), loaded
// on first use and then kept for the other videos; and the same detector
// finding a lost face again (MultiTracker's relocator).

#include "detect/auto_init.h"
#include "model/candide_model.h"
#include "init/init_fit.h"

#include <opencv2/core.hpp>

#include <memory>
#include <optional>
#include <string>

namespace face::tools {

class InitialFaces {
 public:
  // `detector`: auto, dlib or haar (used only by --init auto); `tool` names
  // the tool in what it reports on standard error.
  InitialFaces(const CandideModel& model, const std::string& detector, std::string tool);

  // Throws std::runtime_error with one line when there is no face in `frame0`.
  // With auto and auto_frames() > 1, `video_name` is opened again to read its
  // first frames, whose landmarks fit the shape together (AutoInitializer::initialize_sequence).
  InitialFace resolve(const std::string& init, const cv::Mat& frame0, const std::string& video_name);

  // How many of a video's first frames --init auto fits (1: frame 0 alone).
  void set_auto_frames(int frames);
  int auto_frames() const { return auto_frames_; }
  // The priors of that fit (checked here).
  void set_auto_fit(const LandmarkSequenceFitOptions& options);

  // The state at which `grey` shows the face of a person with `known`'s camera
  // and shape units, or nothing when no face is found there.
  std::optional<State> relocate(const cv::Mat& grey, const InitialFace& known);
  int relocations() const { return relocations_; }

 private:
  const CandideModel& model_;
  DetectorKind detector_;
  std::string tool_;
  AutoInitializer& detector();

  std::unique_ptr<AutoInitializer> auto_;
  int relocations_ = 0;
  int auto_frames_ = 1;
  LandmarkSequenceFitOptions auto_fit_;
};

}  // namespace face::tools
