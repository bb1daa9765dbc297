#pragma once
// The regions of an SFI that the loss test matches one by one
// (track/loss_check.h): an occluder hides part of the face, so it spoils a
// few regions and leaves the rest matching, where a change of light or a lost
// face changes all of them. The SFI rectangle is cut into a grid of
// kSfiRegionColumns × kSfiRegionRows regions by pixel column and row; on
// SFI_1 (96 × 72) the four columns are its right side panel, the two halves
// of the frontal panel and its left side panel. Each region is cut again
// into 2 × 2 cells, the units the backends sum over: the loss test lets each
// cell have its own gain and offset, so that a gradient of light across a
// region (a side light) is not read as a mismatch.

#include "sfi/sfi_layout.h"

#include <cstdint>
#include <vector>

namespace face {

inline constexpr int kSfiRegionColumns = 4;
inline constexpr int kSfiRegionRows = 2;
inline constexpr int kSfiRegions = kSfiRegionColumns * kSfiRegionRows;
inline constexpr int kCellsPerRegionSide = 2;
inline constexpr int kSfiCellColumns = kSfiRegionColumns * kCellsPerRegionSide;
inline constexpr int kSfiCellRows = kSfiRegionRows * kCellsPerRegionSide;
inline constexpr int kSfiCells = kSfiCellColumns * kSfiCellRows;
inline constexpr int kCellsPerRegion = kCellsPerRegionSide * kCellsPerRegionSide;

// The cell of SFI pixel `pixel`, in [0, kSfiCells): cell column + kSfiCellColumns · cell row.
int sfi_cell(const SfiLayout& layout, int pixel);
// sfi_cell of every pixel, in SFI-vector order.
std::vector<std::uint8_t> sfi_cells(const SfiLayout& layout);
// The region a cell lies in, in [0, kSfiRegions): region column + kSfiRegionColumns · region row.
constexpr int region_of_cell(int cell) {
  return (cell % kSfiCellColumns) / kCellsPerRegionSide + kSfiRegionColumns * ((cell / kSfiCellColumns) / kCellsPerRegionSide);
}
// The k-th of region `region`'s cells, k in [0, kCellsPerRegion).
constexpr int cell_of_region(int region, int k) {
  const int column = (region % kSfiRegionColumns) * kCellsPerRegionSide + k % kCellsPerRegionSide;
  const int row = (region / kSfiRegionColumns) * kCellsPerRegionSide + k / kCellsPerRegionSide;
  return column + kSfiCellColumns * row;
}

}  // namespace face
