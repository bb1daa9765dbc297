#pragma once
// A source's --init: an INIT.json (resolve_init), or "auto", which finds the
// face in frame 0 with a detector (detect/auto_init.h), loaded on first use
// and then kept for the other sources; and the same detector finding a lost
// face again (MultiTracker's relocator).

#include "detect/auto_init.h"
#include "model/candide_model.h"
#include "init/init_fit.h"

#include <opencv2/core.hpp>

#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace face {

// Receives one line worth telling the user (a face found, how); the caller
// decides where it goes (a tool's standard error, the library's log).
using FacesLog = std::function<void(const std::string& line)>;

class InitialFaces {
 public:
  // `detector`: auto, dlib or haar (used only by --init auto); `log` may be empty.
  InitialFaces(const CandideModel& model, const std::string& detector, FacesLog log);

  // The face at first_frames[0] (frame 0 of `video_name`): from an INIT.json,
  // or with auto found by the detector, its shape fitted to the landmarks of
  // up to auto_frames() of `first_frames` together
  // (AutoInitializer::initialize_sequence). Throws std::runtime_error with
  // one line when there is no face in frame 0.
  InitialFace resolve(const std::string& init, std::span<const cv::Mat> first_frames, const std::string& video_name);
  // resolve("auto", ...), or nothing when the detector finds no face in
  // first_frames[0] (then why_not() says what it found); with `fit`, those
  // priors (checked) instead of auto_fit()'s, e.g. one source's own pitch.
  std::optional<InitialFace> find_auto(std::span<const cv::Mat> first_frames, const std::string& video_name);
  std::optional<InitialFace> find_auto(std::span<const cv::Mat> first_frames, const std::string& video_name,
                                       const LandmarkSequenceFitOptions& fit);
  const std::string& why_not() const;
  // The same for an INIT.json of several faces ({"faces": [...]}; a plain
  // one is one face); auto gives resolve()'s one face.
  std::vector<InitialFace> resolve_faces(const std::string& init, std::span<const cv::Mat> first_frames,
                                         const std::string& video_name);

  // How many of a video's first frames --init auto fits (1: frame 0 alone).
  void set_auto_frames(int frames);
  int auto_frames() const { return auto_frames_; }
  // The priors of that fit (checked here).
  void set_auto_fit(const LandmarkSequenceFitOptions& options);
  const LandmarkSequenceFitOptions& auto_fit() const { return auto_fit_; }

  // The state at which `grey` shows the face of a person with `known`'s camera
  // and shape units, or nothing when no face is found there.
  std::optional<State> relocate(const cv::Mat& grey, const InitialFace& known);
  int relocations() const { return relocations_; }

  // The detector and model fit behind auto, loaded on first use.
  AutoInitializer& detector();
  void log(const std::string& line) const;
  const CandideModel& model() const { return model_; }

 private:
  const CandideModel& model_;
  DetectorKind detector_;
  FacesLog log_;

  std::unique_ptr<AutoInitializer> auto_;
  int relocations_ = 0;
  int auto_frames_ = 1;
  LandmarkSequenceFitOptions auto_fit_;
};

}  // namespace face
