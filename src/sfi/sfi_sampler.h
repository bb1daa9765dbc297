#pragma once
// Samples one SFI of a face at a state: the per-iteration host step (posed
// mesh → patch maps) followed by the CPU warp.

#include "geometry/camera.h"
#include "model/face_geometry.h"
#include "sfi/patch_maps.h"
#include "sfi/sfi_layout.h"
#include "sfi/warp.h"

#include <opencv2/core.hpp>

#include <array>
#include <memory>

namespace face {

// The three paper SFIs of the standard model, built once and shared by every
// tracker (they depend on the model only).
struct SfiLayouts {
  std::array<SfiLayout, kSfiKindCount> layout;
  const SfiLayout& operator[](SfiKind kind) const { return layout[static_cast<int>(kind)]; }
  static std::shared_ptr<const SfiLayouts> build(const CandideModel& model);
};

GreyView grey_view(const cv::Mat& grey);

// Patch maps of `layout` for the face at state b.
void patch_maps_at(const FaceGeometry& geometry, const Camera& camera, const State& b,
                   const SfiLayout& layout, PatchMaps& maps);

}  // namespace face
