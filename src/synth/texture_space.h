#pragma once
// Texture space: the texture is an image of the NEUTRAL standard Candide model
// (no shape or animation units) seen frontally and orthographically. Model point
// (x, y) goes to texel (u, v) = (u0 + s·x, v0 − s·y): y up becomes v down, and
// texel centres are at integer coordinates. Every vertex keeps these
// coordinates whatever the state, so animation stretches the texture with the
// mesh (a closing eyelid drags the lid's texels over the eye).

#include "model/candide_model.h"

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <array>
#include <vector>

namespace face::synth {

struct TextureSpace {
  float scale = 0;            // texels per model unit
  float u0 = 0, v0 = 0;       // texel of the model origin
  int width = 0, height = 0;  // texture size in texels

  // `face_width_px` texels across the neutral face's x extent, `margin` texels
  // of border all round so bilinear lookups at the mesh edge stay inside.
  static TextureSpace for_model(const CandideModel& model, int face_width_px = 256, int margin = 4);

  Eigen::Vector2f texel_of(const Vec3& point_in_model) const {
    return {u0 + scale * point_in_model.x(), v0 - scale * point_in_model.y()};
  }
  Eigen::Vector2f texel_of(float x, float y) const { return texel_of(Vec3(x, y, 0.0f)); }
  float texels(float model_units) const { return scale * model_units; }
};

// Texture coordinates of every vertex of the neutral standard model.
std::vector<Eigen::Vector2f> texture_coords(const CandideModel& model, const TextureSpace& space);

// The neutral model seen frontally in texture space: per texel, the triangle
// seen there (nearest wins, back faces skipped) and the texel's barycentric
// weights in it. Where triangles overlap in texture space (lids over the
// eyeball) this says whose colour a texel should carry.
struct TexelOwners {
  cv::Mat triangle;     // CV_32S: index into the outward-oriented triangles, or −1
  cv::Mat barycentric;  // CV_32FC3: weights of the triangle's three vertices
};

TexelOwners texel_owners(const CandideModel& model, const TextureSpace& space,
                         const std::vector<std::array<int, 3>>& outward_triangles);

}  // namespace face::synth
