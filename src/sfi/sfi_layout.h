#pragma once
// Stabilized face images (paper section 2.2): fixed-size, shape-free images made
// by mapping every SFI pixel onto a triangle of the neutral standard Candide
// model, seen in one or more "panels" (orthographic views of the model).
//
// SFI pixel (col, row) has its centre at (col, row). Each covered pixel belongs
// to one patch = (panel, triangle); inside a patch the map from SFI coordinates
// to barycentric coordinates is affine, so the whole warp is piecewise affine.
// Pixels are stored sorted by patch, so a patch's pixels form one run; this
// order is the order of the SFI vector x used by training and tracking.

#include "model/candide_model.h"

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace face {

enum class SfiKind { kPose = 0, kUpperFace = 1, kLowerFace = 2 };
inline constexpr int kSfiKindCount = 3;

struct SfiPanel {
  float yaw_deg = 0;  // view rotation about model +y before orthographic projection
  int x0 = 0, y0 = 0, width = 0, height = 0;  // rectangle within the SFI
  // Model-space crop (x_min, x_max, y_min, y_max) fitted into the rectangle;
  // empty (min > max) means "the projected extent of the selected triangles".
  Eigen::Vector4f crop{1, 0, 1, 0};
  int side = 0;  // 0: all triangles; -1: only centroid x < 0; +1: only centroid x > 0
};

struct SfiSpec {
  std::string name;
  int width = 0, height = 0;
  std::vector<SfiPanel> panels;
};

// The paper's three SFIs: SFI_1 96×72 (pose: frontal view and two semi-profile
// views), SFI_2 86×28 (eyebrows and eyes), SFI_3 88×42 (mouth).
SfiSpec paper_sfi_spec(SfiKind kind);

struct SfiPatch {
  int triangle = 0;  // index into the outward-oriented triangle list
  // (λ0 λ1 λ2)ᵀ = M · (col, row, 1)ᵀ. Double: small triangles have large M
  // entries, and float rounding here would shift samples by ~1e-3 px.
  Eigen::Matrix3d bary_from_sfi;
  int begin = 0, end = 0;  // run of pixels [begin, end) in the SFI vector
  // The same map as the per-iteration step uses it, in float on every
  // backend (sfi/patch_maps.h): λ = (⅓ ⅓ ⅓)ᵀ + bary_gradient · ((col, row) − centroid),
  // with `centroid` the triangle's centroid in SFI pixels. Taken about the
  // centroid no large terms cancel, so float keeps samples within ~1e-5 px.
  Eigen::Matrix<float, 3, 2> bary_gradient = Eigen::Matrix<float, 3, 2>::Zero();
  Eigen::Vector2f centroid = Eigen::Vector2f::Zero();
};

// The patch's fields for the per-iteration step, from its SFI-space map.
void set_centroid_form(SfiPatch& patch);

struct SfiLayout {
  std::string name;
  int width = 0, height = 0;
  std::vector<std::array<int, 3>> triangles;  // outward-oriented, model vertex indices
  std::vector<SfiPatch> patches;
  // Per covered pixel, in SFI-vector order: its column, row and patch.
  std::vector<float> col, row;
  std::vector<int> patch_of_pixel;

  int pixel_count() const { return static_cast<int>(col.size()); }
};

SfiLayout build_sfi_layout(const CandideModel& model, const SfiSpec& spec);

}  // namespace face
