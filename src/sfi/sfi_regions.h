#pragma once
// The regions of an SFI that the loss test matches one by one
// (track/loss_check.h): an occluder hides part of the face, so it spoils a
// few regions and leaves the rest matching, where a change of light or a lost
// face changes all of them. The SFI rectangle is cut into a grid of
// kSfiRegionColumns × kSfiRegionRows cells by pixel column and row; on SFI_1
// (96 × 72) the four columns are its right side panel, the two halves of the
// frontal panel and its left side panel.

#include "sfi/sfi_layout.h"

#include <cstdint>
#include <vector>

namespace face {

inline constexpr int kSfiRegionColumns = 4;
inline constexpr int kSfiRegionRows = 2;
inline constexpr int kSfiRegions = kSfiRegionColumns * kSfiRegionRows;

// The region of SFI pixel `pixel`, in [0, kSfiRegions): column cell + kSfiRegionColumns · row cell.
int sfi_region(const SfiLayout& layout, int pixel);
// sfi_region of every pixel, in SFI-vector order.
std::vector<std::uint8_t> sfi_regions(const SfiLayout& layout);

}  // namespace face
