#pragma once
// Painting of the facial features onto a texture canvas, positioned from the
// neutral standard model's vertices (texture_space.h). Internal to
// procedural_face_texture().

#include "model/candide_model.h"
#include "synth/face_texture.h"
#include "synth/texture_space.h"

#include <opencv2/core.hpp>

#include <array>
#include <vector>

namespace face::synth {

struct FeatureCanvas {
  cv::Mat& bgr;  // CV_32FC3, 0..255
  const CandideModel& model;
  const TextureSpace& space;
  const TexelOwners& owners;
  const std::vector<std::array<int, 3>>& triangles;  // outward-oriented, as in `owners`
  const FaceLook& look;
  cv::RNG& rng;

  cv::Point2f at(int vertex) const;        // texel of a neutral vertex
  cv::Point2f at(float x, float y) const;  // texel of a model-frame point
  float texels(float model_units) const { return space.texels(model_units); }
};

void paint_hair(FeatureCanvas& canvas);
void paint_brows(FeatureCanvas& canvas);
void paint_eyes(FeatureCanvas& canvas);
void paint_nose(FeatureCanvas& canvas);
void paint_mouth(FeatureCanvas& canvas);

}  // namespace face::synth
