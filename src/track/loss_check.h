#pragma once
// Whether a tracked frame can be trusted. The paper marks nothing; a tracker
// run on real video must notice when it has lost the face (an occlusion, the
// face leaving the frame, a cut) so that it stops teaching x_ref the
// background and can look for the face again. Evidence, cheapest first: a
// non-finite state, a pose no head takes, the face's centre outside the
// frame, too few SFI_1 pixels inside it, the normalized SFI_1 residual, and
// SFI_1's regions one by one: a partly hidden face leaves the global residual
// within what light also does, but spoils the regions it covers
// (docs/TRACKING.md says how the thresholds were chosen).

#include "backend/residual_stats.h"
#include "geometry/camera.h"
#include "track/tracked_frame.h"
#include "train/region_visibility.h"
#include "train/tracker_options.h"

#include <opencv2/core.hpp>

#include <array>

namespace face {

// The correlation of x with x_ref over a cell's or region's valid pixels (1:
// x is x_ref under some gain > 0 and offset), or NaN where it is not judged:
// fewer than options.min_pixels pixels, or x_ref's std below options.min_contrast.
float region_correlation(const RegionSums& sums, const RegionLossOptions& options);

// Region `region`'s sums: its cells' added up.
RegionSums region_sums(const ResidualStats& stats, int region);

// How well region `region` of SFI_1 matches, light allowed for: the larger of
// its correlation as one (region_correlation of region_sums) and its cells'
// correlations averaged, each cell with a gain and offset of its own and
// weighted by its pixels times x_ref's variance there (sfi/sfi_regions.h).
// A gradient of light across the region (a side light) keeps the cells' near
// 1 where the whole region's fell to 0.3–0.5; where the cells are flat,
// noise decides theirs and the region as one still matches; an occluder
// takes both down. NaN where not judged: fewer than options.min_pixels
// pixels, or a mean x_ref variance in the cells below options.min_contrast².
float pooled_region_correlation(const ResidualStats& stats, int region, const RegionLossOptions& options);

// Each region's correlation over a stream's recent trusted frames (an
// exponential average); NaN where the region has not been judged yet.
using RegionBaseline = std::array<float, kSfiRegions>;
RegionBaseline unseen_regions();

// judged_regions, mismatched_regions, worst_region_correlation and
// worst_update_correlation of `frame`
// (its state already set: the yaw decides whether the side panels are judged)
// from SFI_1's statistics. A judged region mismatches when its
// pooled_region_correlation is below options.min_correlation, or when its
// correlation as one (region_correlation of region_sums) is more than
// options.max_drop below its `baseline`. Regions the training saw less
// squarely than options.min_training_visibility (`seen`), or the frame's
// state less squarely than options.min_current_visibility (`now`), are not
// judged. Returns the correlation as one for each region (NaN where not
// judged), what the baseline follows.
RegionBaseline match_regions(const ResidualStats& stats, const RegionLossOptions& options,
                             const RegionBaseline& baseline, TrackedFrame& frame,
                             const RegionVisibility& seen = fully_seen_regions(),
                             const RegionVisibility& now = fully_seen_regions());

// baseline ← baseline + options.baseline_rate·(correlations − baseline) where
// both are known, the correlation where only it is: after a trusted frame.
void follow_regions(const RegionBaseline& correlations, const RegionLossOptions& options, RegionBaseline& baseline);

// rest_depth: tz of the state the stream was trained at, the scale the
// depth limits are relative to.
LossReason assess_frame(const TrackedFrame& frame, const TrackerOptions& options, const Camera& camera,
                        cv::Size frame_size, float rest_depth);

}  // namespace face
