#include "synth/face_texture.h"

#include "model/mesh_orientation.h"
#include "synth/face_features.h"
#include "synth/noise.h"
#include "synth/paint.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace face::synth {
namespace {

cv::Vec3f jitter(const cv::Vec3f& colour, float amount, cv::RNG& rng) {
  const float scale = 1.0f + amount * static_cast<float>(rng.uniform(-1.0, 1.0));
  cv::Vec3f out = colour * scale;
  for (int k = 0; k < 3; ++k)
    out[k] = std::clamp(out[k] * (1.0f + 0.5f * amount * static_cast<float>(rng.uniform(-1.0, 1.0))), 0.0f, 255.0f);
  return out;
}

// Area-weighted vertex normals of the neutral model, model frame.
std::vector<Vec3> vertex_normals(const CandideModel& model, const std::vector<std::array<int, 3>>& triangles) {
  std::vector<Vec3> normals(model.vertices.size(), Vec3::Zero());
  for (const auto& t : triangles) {
    const Vec3 n = (model.vertices[t[1]] - model.vertices[t[0]]).cross(model.vertices[t[2]] - model.vertices[t[0]]);
    for (int v : t) normals[v] += n;
  }
  for (auto& n : normals) n = n.norm() > 0.0f ? Vec3(n.normalized()) : Vec3(0, 0, 1);
  return normals;
}

// Baked lighting: Lambert from above-front plus a little ambient occlusion for
// the receding parts of the mask. Unowned texels take their neighbours' value.
cv::Mat shading(const CandideModel& model, const TexelOwners& owners,
                const std::vector<std::array<int, 3>>& triangles) {
  const std::vector<Vec3> normals = vertex_normals(model, triangles);
  const Vec3 light = Vec3(-0.35f, 0.45f, 1.0f).normalized();
  cv::Mat shade(owners.triangle.size(), CV_32F, cv::Scalar(0)), owned(owners.triangle.size(), CV_32F, cv::Scalar(0));
  for (int y = 0; y < shade.rows; ++y)
    for (int x = 0; x < shade.cols; ++x) {
      const int t = owners.triangle.at<int>(y, x);
      if (t < 0) continue;
      const cv::Vec3f w = owners.barycentric.at<cv::Vec3f>(y, x);
      Vec3 n = Vec3::Zero();
      float z = 0.0f;
      for (int k = 0; k < 3; ++k) {
        n += w[k] * normals[triangles[t][k]];
        z += w[k] * model.vertices[triangles[t][k]].z();
      }
      const float lambert = std::max(0.0f, n.normalized().dot(light));
      const float occlusion = std::clamp(0.8f + 0.9f * (z + 0.1f), 0.6f, 1.05f);
      shade.at<float>(y, x) = (0.35f + 0.7f * lambert) * occlusion;
      owned.at<float>(y, x) = 1.0f;
    }
  fill_unknown(shade, owned, 2.0);
  cv::GaussianBlur(shade, shade, cv::Size(), 1.0);
  return shade;
}

}  // namespace

FaceLook FaceLook::from_seed(std::uint32_t seed) {
  cv::RNG rng(0x5eedf00dULL ^ (static_cast<std::uint64_t>(seed) * 0x9E3779B97F4A7C15ULL));
  static const cv::Vec3f skins[] = {{150, 178, 222}, {120, 150, 200}, {95, 125, 175}, {165, 190, 230}, {80, 105, 150}};
  static const cv::Vec3f irises[] = {{40, 70, 110}, {150, 120, 80}, {70, 110, 90}, {30, 45, 70}};
  static const cv::Vec3f hairs[] = {{25, 35, 50}, {40, 65, 100}, {20, 22, 25}, {70, 110, 150}};
  FaceLook look;
  look.skin = jitter(skins[rng.uniform(0, 5)], 0.06f, rng);
  look.lip = jitter(cv::Vec3f(95, 90, 175), 0.08f, rng);
  look.iris = jitter(irises[rng.uniform(0, 4)], 0.1f, rng);
  look.hair = jitter(hairs[rng.uniform(0, 4)], 0.1f, rng);
  look.brow = look.hair * 0.9f;
  return look;
}

cv::Mat procedural_face_texture(const CandideModel& model, const TextureSpace& space, std::uint32_t seed) {
  const auto triangles = outward_triangles(model);
  const TexelOwners owners = texel_owners(model, space, triangles);
  const FaceLook look = FaceLook::from_seed(seed);
  cv::RNG rng(0xface0000ULL + seed);
  const cv::Size size(space.width, space.height);

  // Skin: base colour with blotchy low-frequency variation and rosy cheeks.
  cv::Mat canvas(size, CV_32FC3, cv::Scalar(look.skin[0], look.skin[1], look.skin[2]));
  modulate(canvas, fractal_noise(size, space.texels(0.25f), 3, rng), 0.05f);
  FeatureCanvas features{canvas, model, space, owners, triangles, look, rng};
  cv::Mat cheeks = blank_mask(canvas);
  for (float side : {1.0f, -1.0f}) fill_circle(cheeks, features.at(side * 0.33f, -0.2f), space.texels(0.12f));
  blend(canvas, cheeks, cv::Vec3f(look.skin[0] * 0.85f, look.skin[1] * 0.85f, look.skin[2]), 0.5f, space.texels(0.08f));

  paint_hair(features);
  paint_brows(features);
  paint_eyes(features);
  paint_nose(features);
  paint_mouth(features);

  // Baked shading, then grain at two scales (pores and mottling) so that every
  // part of the face has some image gradient.
  const cv::Mat shade = shading(model, owners, triangles);
  for (int y = 0; y < canvas.rows; ++y) {
    auto* c = canvas.ptr<cv::Vec3f>(y);
    const auto* s = shade.ptr<float>(y);
    for (int x = 0; x < canvas.cols; ++x) c[x] *= s[x];
  }
  const cv::Mat mottle = fractal_noise(size, space.texels(0.06f), 2, rng);
  const cv::Mat pores = value_noise(size, 1.5f, rng);
  for (int y = 0; y < canvas.rows; ++y) {
    auto* c = canvas.ptr<cv::Vec3f>(y);
    const auto *m = mottle.ptr<float>(y), *p = pores.ptr<float>(y);
    for (int x = 0; x < canvas.cols; ++x) {
      const float grain = 5.0f * m[x] + 3.5f * p[x];
      c[x] += cv::Vec3f(grain, grain, grain);
    }
  }
  cv::Mat texture;
  canvas.convertTo(texture, CV_8UC3);
  return texture;
}

}  // namespace face::synth
