#pragma once
// What a real camera and scene do to the clean rendering, each optional and
// deterministic for the seed: a moving occluder passing over part of the face,
// slow multiplicative brightness drift, lighting changes (synth/lighting.h) and
// grey-level Gaussian sensor noise (applied in that order; lossy encoding
// comes after, in the video writer).

#include "synth/lighting.h"

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <cstdint>
#include <vector>

namespace face::synth {

struct DegradationOptions {
  float noise_sigma = 0.0f;      // σ of the added grey-level noise, in 0..255 units (0: none)
  float gain_drift = 0.0f;       // largest relative brightness change, e.g. 0.2 = ±20% (0: none)
  bool occlusion = false;        // whether an occluder passes over the face
  float occlusion_start = 0.4f;  // when it starts crossing, as a fraction of the sequence
  float occlusion_end = 0.6f;    // when it has crossed
  float occlusion_size = 0.6f;   // its width as a fraction of the face's width in the image
  LightingOptions lighting;      // gain swings, side light, flicker, a cast shadow

  void Check() const;  // throws std::invalid_argument with a one-line reason
};

class Degrader {
 public:
  // `shadow_edge_x`, `shadow_soft_px`: where the lighting's cast shadow has its edge (Lighting).
  Degrader(const DegradationOptions& options, int frames, double fps, std::uint32_t seed, double shadow_edge_x,
           double shadow_soft_px);

  // Degrades frame `f` in place. The occluder crosses the face whose mesh is
  // `occluder_target`; the side light spans the box of `lit_vertices` (the
  // meshes of the faces in view). Returns where the occluder was drawn
  // (CV_8U, 255 there), empty when it is not in this frame.
  cv::Mat apply(int f, cv::Mat& bgr, const std::vector<Eigen::Vector2f>& occluder_target,
                const std::vector<Eigen::Vector2f>& lit_vertices);

 private:
  cv::Mat occlude(int f, cv::Mat& bgr, const std::vector<Eigen::Vector2f>& target);

  DegradationOptions options_;
  int frames_;
  double fps_;
  std::uint32_t seed_;
  std::vector<double> gain_;      // per frame
  Lighting lighting_;
  float occluder_height_ = 0.5f;  // crossing height within the face's box, 0 top .. 1 bottom
  cv::Mat occluder_texture_;
};

// The fraction of `face_mask`'s pixels (CV_8U) that `occluder` covers: 0 when
// either is empty.
float hidden_fraction(const cv::Mat& occluder, const cv::Mat& face_mask);

}  // namespace face::synth
