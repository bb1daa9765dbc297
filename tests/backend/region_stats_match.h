#pragma once
// The per-region sums of two backends' residual statistics against each
// other, and the correlations the loss test derives from them
// (track/loss_check.h), which is what the sums are for.

#include "backend/residual_stats.h"
#include "track/loss_check.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace face::testing {

// valid_slack: pixels a cell may gain or lose (a sample on a frame edge
// flips when the maps differ by ~1e-5 px); rel: relative bound on the cells'
// sums, taken against the size of the terms summed; correlation: absolute
// bound on the regions' pooled correlations. Returns how many regions had a
// correlation to compare.
inline int expect_regions_match(const ResidualStats& got, const ResidualStats& want, double valid_slack, double rel,
                                 double correlation, const std::string& what) {
  const RegionLossOptions options;
  int judged = 0;
  for (int c = 0; c < kSfiCells; ++c) {
    const RegionSums& g = got.cells[c];
    const RegionSums& w = want.cells[c];
    const std::string where = what + ", cell " + std::to_string(c);
    EXPECT_NEAR(g.valid, w.valid, valid_slack) << where;
    // Σe and Σe·x_ref may cancel to ~0: their bound scales with the terms' size.
    const double e_scale = std::sqrt(w.valid * w.residual_sq) + 1e-6;
    EXPECT_NEAR(g.residual, w.residual, rel * e_scale + valid_slack * 0.01) << where << ": Σe";
    EXPECT_NEAR(g.residual_reference, w.residual_reference, rel * e_scale + valid_slack * 0.01) << where << ": Σe·x_ref";
    EXPECT_NEAR(g.residual_sq, w.residual_sq, rel * w.residual_sq + valid_slack * 0.01) << where << ": Σe²";
    EXPECT_NEAR(g.reference, w.reference, rel * w.reference + valid_slack) << where << ": Σx_ref";
    EXPECT_NEAR(g.reference_sq, w.reference_sq, rel * w.reference_sq + valid_slack) << where << ": Σx_ref²";
  }
  for (int r = 0; r < kSfiRegions; ++r) {
    const float cg = pooled_region_correlation(got, r, options), cw = pooled_region_correlation(want, r, options);
    if (std::isnan(cw)) continue;
    ++judged;
    EXPECT_NEAR(cg, cw, correlation) << what << ", region " << r << ": correlation";
  }
  double valid = 0;
  for (const RegionSums& w : want.cells) valid += w.valid;
  EXPECT_EQ(valid, want.valid) << what << ": the cells partition the valid pixels";
  return judged;
}

}  // namespace face::testing
