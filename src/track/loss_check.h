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
#include "train/tracker_options.h"

#include <opencv2/core.hpp>

#include <array>

namespace face {

// The correlation of x with x_ref over a region's valid pixels (1: x is x_ref
// under some gain > 0 and offset), or NaN where the region is not judged:
// fewer than options.min_pixels pixels, or x_ref's std below options.min_contrast.
float region_correlation(const RegionSums& sums, const RegionLossOptions& options);

// Each region's correlation over a stream's recent trusted frames (an
// exponential average); NaN where the region has not been judged yet.
using RegionBaseline = std::array<float, kSfiRegions>;
RegionBaseline unseen_regions();

// judged_regions, mismatched_regions and worst_region_correlation of `frame`
// (its state already set: the yaw decides whether the side panels are judged)
// from SFI_1's statistics. A judged region mismatches below
// options.min_correlation, or more than options.max_drop below its
// `baseline`. Returns each region's correlation (NaN where not judged).
RegionBaseline match_regions(const ResidualStats& stats, const RegionLossOptions& options,
                             const RegionBaseline& baseline, TrackedFrame& frame);

// baseline ← baseline + options.baseline_rate·(correlations − baseline) where
// both are known, the correlation where only it is: after a trusted frame.
void follow_regions(const RegionBaseline& correlations, const RegionLossOptions& options, RegionBaseline& baseline);

// rest_depth: tz of the state the stream was trained at, the scale the
// depth limits are relative to.
LossReason assess_frame(const TrackedFrame& frame, const TrackerOptions& options, const Camera& camera,
                        cv::Size frame_size, float rest_depth);

}  // namespace face
