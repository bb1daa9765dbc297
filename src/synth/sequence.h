#pragma once
// A synthetic sequence with exact ground truth: the scene (one to three
// faces, each with its texture, shape and state trajectory; the background),
// what the faces do (synth/scenario.h) and the degradations, frame by frame;
// and writing it as video + init.json (face 0, frame 0) + truth.csv in the
// contract's formats (docs/CONTRACT.md), each file whole or not at all. With
// several faces (or a scenario), truth.csv has a face_id and a
// visible_fraction column and one row per face in view, and every face gets
// its own init_<id>.json (docs/TRACKING.md, "Several faces").

#include "geometry/camera.h"
#include "model/candide_model.h"
#include "synth/degradations.h"
#include "synth/scenario.h"
#include "synth/scene.h"
#include "synth/trajectory.h"
#include "synth/video_output.h"

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <filesystem>
#include <functional>
#include <optional>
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
  int faces = 1;                           // faces in the video, 1-3 (the photo texture goes to face 0)
  bool own_shape = false;                  // one face: a person's own shape units, not Candide's mean face
  std::optional<Scenario> scenario;        // what they do; default_scenario(faces) when not set
  TrajectoryOptions trajectory;            // each face's own motion, and the seed for everything
  DegradationOptions degradation;          // the occluder crosses face 0; light and noise cover the frame

  Scenario resolved_scenario() const { return scenario.value_or(default_scenario(faces)); }
  // Truth per face (face_id, visible_fraction; init_<id>.json) rather than the single-face files.
  bool several_faces() const { return faces > 1 || resolved_scenario() != Scenario::kNone; }
  void Check() const;  // throws std::invalid_argument with a one-line reason
};

// Frame size and the faces' own motion that suit 2-3 faces (cca-synth takes
// these unless told otherwise): 640×480, modest turns and expressions, so the
// scenario's walks dominate and each face stays easy to detect.
void use_several_face_defaults(SynthOptions& options);

// One face's truth in one frame.
struct FaceTruth {
  int id = 0;
  State state = State::Zero();
  std::vector<Eigen::Vector2f> vertices_in_image;  // the true mesh
  cv::Mat visible_mask;                            // CV_8U, 255 where its face is seen (the occluder aside)
  float visible_fraction = 0.0f;                   // of its own pixels, neither behind another face nor outside the frame
  float occluded_fraction = 0.0f;                  // of its seen pixels, hidden by the occluder
};

struct SynthFrame {
  cv::Mat bgr;                                     // the degraded frame, before encoding
  // Face 0's truth, kept for the single-face users (also when out of view):
  cv::Mat face_mask;                               // CV_8U, 255 where its face is seen
  std::vector<Eigen::Vector2f> vertices_in_image;  // its true mesh
  float occluded_fraction = 0.0f;                  // of its seen pixels, hidden by the occluder
  std::vector<FaceTruth> faces;                    // every face at least partly in the frame, by id
};

class SyntheticSequence {
 public:
  // Builds the textures (procedural, or face 0's from the photo), background
  // and trajectories. Throws std::invalid_argument when the faces do not all
  // fit, whole and apart, in frame 0.
  SyntheticSequence(const CandideModel& model, const SynthOptions& options);

  int frame_count() const { return static_cast<int>(states_.at(0).size()); }
  int face_count() const { return static_cast<int>(states_.size()); }
  const State& state(int f) const { return state(0, f); }  // face 0's
  const State& state(int face, int f) const { return states_.at(face).at(f); }
  const Scene& scene() const { return scene_; }
  SynthFrame frame(int f);

 private:
  Scene scene_;
  std::vector<std::vector<State>> states_;  // [face][frame]
  Degrader degrader_;
};

// Called after each frame with (frames done, total).
using Progress = std::function<void(int, int)>;

// Writes the sequence into options.out_dir; returns the video's path. Nothing
// is written when the options or the layout are rejected.
std::filesystem::path write_synthetic_sequence(const CandideModel& model, const SynthOptions& options,
                                               const Progress& progress = {});

}  // namespace face::synth
