#pragma once
// A synthetic sequence with exact ground truth: the scene (face texture,
// background), the state trajectory and the degradations, frame by frame; and
// writing it as video + init.json (frame 0) + truth.csv in the contract's
// formats (docs/CONTRACT.md), each file whole or not at all.

#include "geometry/camera.h"
#include "model/candide_model.h"
#include "synth/degradations.h"
#include "synth/scene.h"
#include "synth/trajectory.h"
#include "synth/video_output.h"

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <filesystem>
#include <functional>
#include <vector>

namespace face::synth {

struct SynthOptions {
  std::filesystem::path out_dir;           // created if missing; gets video.*, init.json, truth.csv
  int width = 360, height = 288;           // frame size: the paper's video is 360×288
  float face_px = 120.0f;                  // face width in pixels at the rest depth (100-140 like the paper's)
  OutputCodec codec = OutputCodec::kH264;  // lossy like real video; kLossless for exact pixels
  std::filesystem::path texture_photo;     // optional photo texture ...
  std::filesystem::path texture_init;      // ... and its INIT.json (vertices_2d or landmarks68), or:
  std::vector<Eigen::Vector2f> texture_vertices;  // the mesh on the photo given directly (113 points)
  float focal_px = 0.0f;                   // the camera's focal length (0: the contract's default, the width)
  bool overlay = false;                    // also write overlay.* with the true mesh drawn
  TrajectoryOptions trajectory;            // motion, and the seed for everything
  DegradationOptions degradation;

  void Check() const;  // throws std::invalid_argument with a one-line reason
};

struct SynthFrame {
  cv::Mat bgr;                                     // the degraded frame, before encoding
  cv::Mat face_mask;                               // CV_8U, 255 where the face is drawn
  std::vector<Eigen::Vector2f> vertices_in_image;  // the true mesh
  float occluded_fraction = 0.0f;                  // of the face's pixels, hidden by the occluder
};

class SyntheticSequence {
 public:
  // Builds the texture (procedural, or from the photo), background and trajectory.
  SyntheticSequence(const CandideModel& model, const SynthOptions& options);

  int frame_count() const { return static_cast<int>(states_.size()); }
  const State& state(int f) const { return states_.at(f); }
  const Scene& scene() const { return scene_; }
  SynthFrame frame(int f);

 private:
  Scene scene_;
  std::vector<State> states_;
  Degrader degrader_;
};

// Called after each frame with (frames done, total).
using Progress = std::function<void(int, int)>;

// Writes the sequence into options.out_dir; returns the video's path.
std::filesystem::path write_synthetic_sequence(const CandideModel& model, const SynthOptions& options,
                                               const Progress& progress = {});

}  // namespace face::synth
