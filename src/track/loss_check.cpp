#include "track/loss_check.h"

#include <algorithm>
#include <cmath>

namespace face {

namespace {

// x_ref's variance over a cell's or region's valid pixels, and the
// correlation of x with it there (0 where x is flat: a uniform occluder).
struct Match {
  double variance = 0;
  double correlation = 0;
};
Match match_of(const RegionSums& r) {
  Match m;
  if (r.valid < 2) return m;
  // With e = x − x_ref: var x = var x_ref + 2 cov(e, x_ref) + var e, cov(x, x_ref) = var x_ref + cov(e, x_ref).
  const double n = r.valid;
  const double mean_ref = r.reference / n, mean_e = r.residual / n;
  m.variance = std::max(r.reference_sq / n - mean_ref * mean_ref, 0.0);
  const double var_e = std::max(r.residual_sq / n - mean_e * mean_e, 0.0);
  const double cov_e_ref = r.residual_reference / n - mean_e * mean_ref;
  const double var_x = m.variance + 2 * cov_e_ref + var_e;
  if (m.variance > 0 && var_x > 1e-12)
    m.correlation = std::clamp((m.variance + cov_e_ref) / std::sqrt(var_x * m.variance), -1.0, 1.0);
  return m;
}

bool contrasted(double variance, const RegionLossOptions& options) {
  const double contrast = static_cast<double>(options.min_contrast);
  return variance >= contrast * contrast && variance > 0;
}

// The region's correlation as one, and the pooled one (NaN where not judged).
struct RegionCorrelations {
  float whole = NAN;
  float pooled = NAN;
};
RegionCorrelations correlations_of(const ResidualStats& stats, int region, const RegionLossOptions& options) {
  RegionCorrelations out;
  double pixels = 0, weight = 0, weighted = 0;
  for (int k = 0; k < kCellsPerRegion; ++k) {
    const RegionSums& cell = stats.cells[static_cast<std::size_t>(cell_of_region(region, k))];
    const Match m = match_of(cell);
    pixels += cell.valid;
    weight += cell.valid * m.variance;
    weighted += cell.valid * m.variance * m.correlation;
  }
  if (pixels < options.min_pixels || !contrasted(weight / pixels, options)) return out;
  out.whole = region_correlation(region_sums(stats, region), options);
  // Where the cells are flat, their noise decides their correlations, and
  // the structure between them (the region as one) is what matches.
  const auto cells = static_cast<float>(weighted / weight);
  out.pooled = std::isnan(out.whole) ? cells : std::max(out.whole, cells);
  return out;
}

}  // namespace

float region_correlation(const RegionSums& r, const RegionLossOptions& options) {
  if (r.valid < options.min_pixels) return NAN;
  const Match m = match_of(r);
  return contrasted(m.variance, options) ? static_cast<float>(m.correlation) : NAN;
}

RegionSums region_sums(const ResidualStats& stats, int region) {
  RegionSums out;
  for (int k = 0; k < kCellsPerRegion; ++k) {
    const RegionSums& c = stats.cells[static_cast<std::size_t>(cell_of_region(region, k))];
    out.valid += c.valid;
    out.residual += c.residual;
    out.residual_sq += c.residual_sq;
    out.reference += c.reference;
    out.reference_sq += c.reference_sq;
    out.residual_reference += c.residual_reference;
  }
  return out;
}

float pooled_region_correlation(const ResidualStats& stats, int region, const RegionLossOptions& options) {
  return correlations_of(stats, region, options).pooled;
}

RegionBaseline unseen_regions() {
  RegionBaseline b;
  b.fill(NAN);
  return b;
}

RegionBaseline match_regions(const ResidualStats& stats, const RegionLossOptions& options,
                             const RegionBaseline& baseline, TrackedFrame& frame, const RegionVisibility& seen,
                             const RegionVisibility& now) {
  RegionBaseline correlations = unseen_regions();
  frame.judged_regions = frame.mismatched_regions = 0;
  frame.worst_region_correlation = frame.worst_update_correlation = 1;
  if (!options.enabled) return correlations;
  const bool side_panels = std::abs(frame.state[kRy]) <= options.side_panel_max_yaw_deg;
  for (int k = 0; k < kSfiRegions; ++k) {
    const int column = k % kSfiRegionColumns;
    if (!side_panels && (column == 0 || column == kSfiRegionColumns - 1)) continue;
    const RegionCorrelations r = correlations_of(stats, k, options);
    if (std::isnan(r.pooled)) continue;
    frame.worst_update_correlation = std::min(frame.worst_update_correlation, r.pooled);
    if (seen[k] < options.min_training_visibility) continue;  // its reference is a grazing view
    if (now[k] < options.min_current_visibility) continue;    // so is this frame's view of it
    // The sudden-fall test watches the region as one, whose correlation
    // noise moves least; light moves it slowly (NaN baselines compare false).
    correlations[k] = r.whole;
    ++frame.judged_regions;
    frame.mismatched_regions += r.pooled < options.min_correlation || r.whole < baseline[k] - options.max_drop;
    frame.worst_region_correlation = std::min(frame.worst_region_correlation, r.pooled);
  }
  return correlations;
}

void follow_regions(const RegionBaseline& correlations, const RegionLossOptions& options, RegionBaseline& baseline) {
  for (int k = 0; k < kSfiRegions; ++k) {
    if (std::isnan(correlations[k])) continue;
    baseline[k] = std::isnan(baseline[k]) ? correlations[k]
                                          : baseline[k] + options.baseline_rate * (correlations[k] - baseline[k]);
  }
}

LossReason assess_frame(const TrackedFrame& frame, const TrackerOptions& options, const Camera& camera,
                        cv::Size frame_size, float rest_depth) {
  const State& b = frame.state;
  if (!is_usable(b)) return LossReason::kNumeric;
  const LossLimits& limits = options.loss;
  for (int axis : {kRx, kRy, kRz})
    if (std::abs(b[axis]) > limits.max_rotation_deg) return LossReason::kImplausiblePose;
  const float depth_ratio = b[kTz] / rest_depth;
  if (depth_ratio < limits.min_depth_ratio || depth_ratio > limits.max_depth_ratio)
    return LossReason::kImplausiblePose;
  // The model's origin lies inside the head, near the nose: when it projects
  // outside the image, most of the face does too.
  const Eigen::Vector2f centre = camera.project({b[kTx], b[kTy], b[kTz]});
  if (!(centre.x() >= -0.5f && centre.y() >= -0.5f && centre.x() <= static_cast<float>(frame_size.width) - 0.5f &&
        centre.y() <= static_cast<float>(frame_size.height) - 0.5f))
    return LossReason::kOutOfFrame;
  if (frame.valid_fraction < options.min_valid_fraction) return LossReason::kOutOfFrame;
  if (!(frame.normalized_residual <= options.lost_residual)) return LossReason::kResidual;
  if (frame.mismatched_regions > 0) return LossReason::kResidual;
  return LossReason::kNone;
}

}  // namespace face
