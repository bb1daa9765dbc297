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

namespace face {

using RegionVisibility = std::array<float, kSfiRegions>;

// Every region fully seen: what a stream with no training pose to go by gets.
RegionVisibility fully_seen_regions();

// Of `layout`'s regions (SFI_1's) at state b, in [0, 1]; 1 for a region
// without pixels.
RegionVisibility region_visibility(const FaceGeometry& geometry, const State& b, const SfiLayout& layout);

}  // namespace face
