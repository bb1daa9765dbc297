#pragma once
// The per-iteration host step of the warp: from the posed mesh, one affine map
// per SFI patch taking SFI pixel coordinates to image coordinates, plus whether
// the patch's triangle faces the camera. The same table feeds the CPU warp and
// the GPU shaders, so its layout is fixed: 8 floats per patch,
//   [a00 a01 a02 visible  a10 a11 a12 0]  with  (u, v) = A · (col, row, 1).

#include "geometry/camera.h"
#include "model/candide_model.h"
#include "sfi/sfi_layout.h"

#include <span>
#include <vector>

namespace face {

inline constexpr int kPatchMapFloats = 8;

struct PatchMaps {
  std::vector<float> table;  // kPatchMapFloats per patch
  int patch_count() const { return static_cast<int>(table.size()) / kPatchMapFloats; }
  bool visible(int patch) const { return table[patch * kPatchMapFloats + 3] != 0.0f; }
};

// A triangle is visible when its outward normal points towards the camera
// centre and it lies in front of the camera. Float, in the order of
// shaders/pose.comp, which computes the same table on the device:
//   a_0j = Σ_k u_k·G_kj,  a_02 = (u_0 + u_1 + u_2)/3 − a_00·c − a_01·r
// for the triangle's image corners u_k, the patch's bary_gradient G and
// centroid (c, r) (sfi/sfi_layout.h); the same for the second row with v_k.
void compute_patch_maps(const SfiLayout& layout, std::span<const Vec3> vertices_in_camera,
                        const Camera& camera, PatchMaps& out);

}  // namespace face
