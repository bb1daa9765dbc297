#include "sfi/sfi_layout.h"

#include "geometry/pose.h"
#include "model/mesh_orientation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

namespace face {
namespace {

// A view sees a triangle only when its normal is clearly turned towards the
// viewer; slivers seen edge-on would be sampled at a tiny, noisy scale.
constexpr float kMinFacing = 0.15f;

SfiPanel frontal(int x0, int width, int height, Eigen::Vector4f crop = {1, 0, 1, 0}) {
  SfiPanel p;
  p.x0 = x0;
  p.width = width;
  p.height = height;
  p.crop = crop;
  return p;
}

}  // namespace

SfiSpec paper_sfi_spec(SfiKind kind) {
  switch (kind) {
    case SfiKind::kPose: {
      // The frontal face in the middle; each side panel is the near half of the
      // face seen from 45°, where that half's texture is least foreshortened.
      SfiPanel right_half = frontal(0, 24, 72);
      right_half.yaw_deg = 45.0f;
      right_half.side = -1;
      SfiPanel left_half = frontal(72, 24, 72);
      left_half.yaw_deg = -45.0f;
      left_half.side = +1;
      return {"SFI_1", 96, 72, {right_half, frontal(24, 48, 72), left_half}};
    }
    case SfiKind::kUpperFace:  // both eyebrows and eyes
      return {"SFI_2", 86, 28, {frontal(0, 86, 28, {-0.54f, 0.54f, 0.06f, 0.412f})}};
    case SfiKind::kLowerFace:  // the mouth, from below the nose to the chin
      return {"SFI_3", 88, 42, {frontal(0, 88, 42, {-0.38f, 0.38f, -0.64f, -0.277f})}};
  }
  throw std::invalid_argument("unknown SFI kind");
}

void set_centroid_form(SfiPatch& patch) {
  patch.bary_gradient = patch.bary_from_sfi.block<3, 2>(0, 0).cast<float>();
  // The SFI corners are the columns of bary_from_sfi's inverse (rows col, row, 1).
  const Eigen::Matrix3d corners = patch.bary_from_sfi.inverse();
  patch.centroid = corners.block<2, 3>(0, 0).rowwise().mean().cast<float>();
}

SfiLayout build_sfi_layout(const CandideModel& model, const SfiSpec& spec) {
  if (spec.width <= 0 || spec.height <= 0 || spec.panels.empty())
    throw std::invalid_argument("SFI '" + spec.name + "' has no size or no panel");
  SfiLayout layout;
  layout.name = spec.name;
  layout.width = spec.width;
  layout.height = spec.height;
  layout.triangles = outward_triangles(model);

  const int pixels = spec.width * spec.height;
  std::vector<float> depth(pixels, -std::numeric_limits<float>::infinity());
  std::vector<int> owner(pixels, -1);  // index into `candidates`
  struct Candidate { int triangle; Eigen::Matrix3d bary_from_sfi; };
  std::vector<Candidate> candidates;

  for (const SfiPanel& panel : spec.panels) {
    if (panel.x0 < 0 || panel.y0 < 0 || panel.width <= 0 || panel.height <= 0 ||
        panel.x0 + panel.width > spec.width || panel.y0 + panel.height > spec.height)
      throw std::invalid_argument("SFI '" + spec.name + "': a panel lies outside the image");
    const Eigen::Matrix3f view = rotation_from_degrees(0.0f, panel.yaw_deg, 0.0f);
    std::vector<Vec3> seen(model.vertices.size());
    for (size_t v = 0; v < seen.size(); ++v) seen[v] = view * model.vertices[v];

    std::vector<int> selected;
    Eigen::Vector4f extent(1e9f, -1e9f, 1e9f, -1e9f);
    for (int t = 0; t < static_cast<int>(layout.triangles.size()); ++t) {
      const auto& tri = layout.triangles[t];
      const Vec3 centroid_model = (model.vertices[tri[0]] + model.vertices[tri[1]] + model.vertices[tri[2]]) / 3.0f;
      if (panel.side != 0 && centroid_model.x() * static_cast<float>(panel.side) <= 0.0f) continue;
      const Vec3 normal = (seen[tri[1]] - seen[tri[0]]).cross(seen[tri[2]] - seen[tri[0]]);
      if (normal.norm() == 0.0f || normal.z() < kMinFacing * normal.norm()) continue;
      selected.push_back(t);
      for (int k : tri) {
        extent[0] = std::min(extent[0], seen[k].x());
        extent[1] = std::max(extent[1], seen[k].x());
        extent[2] = std::min(extent[2], seen[k].y());
        extent[3] = std::max(extent[3], seen[k].y());
      }
    }
    const Eigen::Vector4f crop = panel.crop[0] < panel.crop[1] ? panel.crop : extent;
    const float scale = std::min(static_cast<float>(panel.width) / (crop[1] - crop[0]),
                                 static_cast<float>(panel.height) / (crop[3] - crop[2]));
    const float mid_x = 0.5f * (crop[0] + crop[1]), mid_y = 0.5f * (crop[2] + crop[3]);
    // The crop box spans the panel's pixel edges; pixel centres are integers.
    auto to_sfi = [&](const Vec3& p) {
      return Eigen::Vector2f(static_cast<float>(panel.x0) - 0.5f + 0.5f * static_cast<float>(panel.width) + scale * (p.x() - mid_x),
                             static_cast<float>(panel.y0) - 0.5f + 0.5f * static_cast<float>(panel.height) - scale * (p.y() - mid_y));
    };

    for (int t : selected) {
      const auto& tri = layout.triangles[t];
      Eigen::Matrix3d corners;
      for (int k = 0; k < 3; ++k) corners.col(k) << to_sfi(seen[tri[k]]).cast<double>(), 1.0;
      if (std::abs(corners.determinant()) < 1e-6) continue;
      const Eigen::Matrix3d bary_from_sfi = corners.inverse();
      const int c0 = std::max(panel.x0, static_cast<int>(std::floor(corners.row(0).minCoeff())));
      const int c1 = std::min(panel.x0 + panel.width - 1, static_cast<int>(std::ceil(corners.row(0).maxCoeff())));
      const int r0 = std::max(panel.y0, static_cast<int>(std::floor(corners.row(1).minCoeff())));
      const int r1 = std::min(panel.y0 + panel.height - 1, static_cast<int>(std::ceil(corners.row(1).maxCoeff())));
      const int candidate = static_cast<int>(candidates.size());
      candidates.push_back({t, bary_from_sfi});
      for (int r = r0; r <= r1; ++r) {
        for (int c = c0; c <= c1; ++c) {
          const Eigen::Vector3f bary = (bary_from_sfi * Eigen::Vector3d(c, r, 1.0)).cast<float>();
          if (bary.minCoeff() < -1e-5f) continue;
          const float z = bary[0] * seen[tri[0]].z() + bary[1] * seen[tri[1]].z() + bary[2] * seen[tri[2]].z();
          const int pixel = r * spec.width + c;
          if (z > depth[pixel]) {
            depth[pixel] = z;
            owner[pixel] = candidate;
          }
        }
      }
    }
  }

  // Group covered pixels by patch, keeping candidate order and raster order.
  std::vector<std::vector<int>> pixels_of(candidates.size());
  for (int pixel = 0; pixel < pixels; ++pixel)
    if (owner[pixel] >= 0) pixels_of[owner[pixel]].push_back(pixel);
  for (size_t c = 0; c < candidates.size(); ++c) {
    if (pixels_of[c].empty()) continue;
    SfiPatch patch{candidates[c].triangle, candidates[c].bary_from_sfi, layout.pixel_count(), 0};
    set_centroid_form(patch);
    const int patch_index = static_cast<int>(layout.patches.size());
    for (int pixel : pixels_of[c]) {
      layout.col.push_back(static_cast<float>(pixel % spec.width));
      layout.row.push_back(static_cast<float>(pixel / spec.width));
      layout.patch_of_pixel.push_back(patch_index);
    }
    patch.end = layout.pixel_count();
    layout.patches.push_back(patch);
  }
  if (layout.pixel_count() == 0) throw std::invalid_argument("SFI '" + spec.name + "' covers no pixel");
  return layout;
}

}  // namespace face
