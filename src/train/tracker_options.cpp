#include "train/tracker_options.h"

#include "train/stages.h"
#include "train/training_grid.h"

#include <stdexcept>
#include <string>

namespace face {

void TrackerOptions::Check() const {
  variant_stages(variant);  // throws for a variant other than 1, 2, 3
  auto fail = [](const std::string& what) { throw std::invalid_argument("tracker option " + what); };
  if (iterations < 1 || iterations > 100) fail("iterations must be in 1..100");
  if (!(alpha >= 0.0f && alpha <= 1.0f)) fail("alpha must be in [0, 1]");
  if (!(first_step > 0.0f && first_step <= 1.0f)) fail("first_step must be in (0, 1]");
  if (!(step > 0.0f && step <= 1.0f)) fail("step must be in (0, 1]");
  if (!(eyes_step >= 0.0f && eyes_step <= 1.0f)) fail("eyes_step must be 0 or in (0, 1]");
  if (!(refinement.scale >= 0.0f && refinement.scale < 1.0f)) fail("refinement.scale must be in [0, 1)");
  if (!(refinement.animation_scale > 0.0f && refinement.animation_scale <= 1.0f))
    fail("refinement.animation_scale must be in (0, 1]");
  if (refinement.from_iteration < 0) fail("refinement.from_iteration must not be negative");
  if (!(refinement.ridge >= 0.0)) fail("refinement.ridge must not be negative");
  if (!(motion_prediction >= 0.0f && motion_prediction <= 1.0f)) fail("motion_prediction must be in [0, 1]");
  if (!(perturbation.rotation_deg > 0.0f && perturbation.rotation_deg <= 45.0f))
    fail("rotation range must be in (0, 45] degrees");
  if (!(perturbation.translation_face_widths > 0.0f && perturbation.translation_face_widths <= 0.5f))
    fail("translation range must be in (0, 0.5] face widths");
  if (!(lost_residual > 0.0f)) fail("lost_residual must be positive");
  if (!(regions.min_correlation > -1.0f && regions.min_correlation < 1.0f))
    fail("regions.min_correlation must be in (-1, 1)");
  if (!(regions.min_update_correlation >= regions.min_correlation && regions.min_update_correlation <= 1.0f))
    fail("regions.min_update_correlation must be in [min_correlation, 1]");
  if (!(regions.covered_correlation > -1.0f && regions.covered_correlation < 1.0f))
    fail("regions.covered_correlation must be in (-1, 1)");
  if (!(regions.max_drop > 0.0f)) fail("regions.max_drop must be positive");
  if (!(regions.min_training_visibility >= 0.0f && regions.min_training_visibility <= 1.0f))
    fail("regions.min_training_visibility must be in [0, 1]");
  if (!(regions.min_current_visibility >= 0.0f && regions.min_current_visibility <= 1.0f))
    fail("regions.min_current_visibility must be in [0, 1]");
  if (!(min_training_facing >= 0.0f && min_training_facing < 0.9f)) fail("min_training_facing must be in [0, 0.9)");
  if (!(regions.reanchor_visibility >= 0.0f && regions.reanchor_visibility <= 1.0f))
    fail("regions.reanchor_visibility must be in [0, 1]");
  if (!(regions.baseline_rate > 0.0f && regions.baseline_rate <= 1.0f)) fail("regions.baseline_rate must be in (0, 1]");
  if (!(regions.min_contrast >= 0.0f)) fail("regions.min_contrast must not be negative");
  if (!(regions.side_panel_max_yaw_deg >= 0.0f)) fail("regions.side_panel_max_yaw_deg must not be negative");
  if (regions.min_pixels < 2) fail("regions.min_pixels must be at least 2");
  if (!(min_valid_fraction >= 0.0f && min_valid_fraction <= 1.0f)) fail("min_valid_fraction must be in [0, 1]");
  if (!(loss.max_rotation_deg > 0.0f)) fail("loss.max_rotation_deg must be positive");
  if (!(loss.min_depth_ratio > 0.0f && loss.min_depth_ratio < 1.0f && loss.max_depth_ratio > 1.0f))
    fail("loss depth ratios must satisfy 0 < min < 1 < max");
  if (recovery.relocate_every < 1) fail("recovery.relocate_every must be at least 1");
  if (recovery.hold_frames < 1) fail("recovery.hold_frames must be at least 1");
  if (recovery.retrain_after < 1) fail("recovery.retrain_after must be at least 1");
  if (recovery.retrain_after_partial < recovery.retrain_after)
    fail("recovery.retrain_after_partial must be at least recovery.retrain_after");
  if (!(recovery.retrain_residual > 0.0f)) fail("recovery.retrain_residual must be positive");
  if (train_invariance && invariance_states < 1 + 2 * static_cast<int>(std::size(kGridLevels)) * kPoseSize)
    fail("invariance_states must cover the single-axis sweeps of the pose group");
  regression.Check();
  photometric.Check();
}

}  // namespace face
