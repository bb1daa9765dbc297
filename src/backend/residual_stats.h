#pragma once
// The statistics of x − x_ref that a backend gives back for an SFI (its
// sums, which the host turns into the loss test's measures,
// track/loss_check.h): over all valid pixels, and per cell of the loss
// test's regions (sfi/sfi_regions.h). Every backend adds them up pixel by
// pixel as add() does.

#include "sfi/sfi_regions.h"

#include <array>

namespace face {

// Over one cell's (or region's) valid pixels: enough for the correlation of x
// with x_ref there, which a change of gain and offset keeps and an occluder breaks.
struct RegionSums {
  double valid = 0;               // pixels
  double residual = 0;            // Σ (x − x_ref)
  double residual_sq = 0;         // Σ (x − x_ref)²
  double reference = 0;           // Σ x_ref
  double reference_sq = 0;        // Σ x_ref²
  double residual_reference = 0;  // Σ (x − x_ref)·x_ref
};
inline constexpr int kRegionSumCount = 6;

struct ResidualStats {
  int valid = 0;             // pixels that could be sampled
  double residual_sq = 0;    // Σ (x − x_ref)² over them
  double reference_sum = 0;  // Σ x_ref and Σ x_ref² over them (for its variance)
  double reference_sq = 0;
  std::array<RegionSums, kSfiCells> cells{};

  // One valid pixel of cell `cell`: e = x − x_ref (rounded to float, as
  // every backend forms it), x_ref.
  void add(int cell, float e, float reference) {
    const double de = e, dr = reference;
    ++valid;
    residual_sq += de * de;
    reference_sum += dr;
    reference_sq += dr * dr;
    RegionSums& r = cells[static_cast<std::size_t>(cell)];
    r.valid += 1;
    r.residual += de;
    r.residual_sq += de * de;
    r.reference += dr;
    r.reference_sq += dr * dr;
    r.residual_reference += de * dr;
  }
};

}  // namespace face
