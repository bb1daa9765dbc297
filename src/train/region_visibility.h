#pragma once
// How squarely the face's surface under each SFI_1 region faced the camera
// when x_ref was sampled: the mean |cos| of the angle between each pixel's
// triangle normal and the ray to it. A region seen at a grazing angle (the
// far half of a face turned 20° or more) holds a smeared, self-occluded
// reference, which no later view matches: the loss test does not judge it
// (RegionLossOptions::min_training_visibility).

#include "model/face_geometry.h"
#include "sfi/sfi_layout.h"
#include "sfi/sfi_regions.h"

#include <array>
#include <vector>

namespace face {

using RegionVisibility = std::array<float, kSfiRegions>;

// Every region fully seen: what a stream with no training pose to go by gets.
RegionVisibility fully_seen_regions();

// Per pixel of `layout` (any SFI) at state b: the |cos| of its triangle.
std::vector<float> pixel_facing(const FaceGeometry& geometry, const State& b, const SfiLayout& layout);

// Of `layout`'s regions (SFI_1's) at state b, in [0, 1]; 1 for a region
// without pixels.
RegionVisibility region_visibility(const FaceGeometry& geometry, const State& b, const SfiLayout& layout);

// region_visibility() with the pixels' bookkeeping done once, for checks
// while tracking (MultiTracker's re-anchoring, and the loss test's second
// look at a mismatching frame): ~1 µs a call instead of ~30.
class RegionVisibilityMeter {
 public:
  explicit RegionVisibilityMeter(const SfiLayout& layout);  // `layout` must outlive the meter
  RegionVisibility operator()(const FaceGeometry& geometry, const State& b) const;

 private:
  const SfiLayout* layout_;
  std::vector<RegionVisibility> share_;  // per triangle: its share of each region's pixels
  std::array<bool, kSfiRegions> empty_{};
};

}  // namespace face
