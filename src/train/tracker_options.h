#pragma once
// Everything that tunes the tracker, with the paper's values as defaults.

#include "cca/options.h"
#include "train/photometric_options.h"
#include "train/state_limits.h"

namespace face {

// Geometry no tracked head reaches (track/loss_check.h): beyond these the
// state has run away, whatever the residual says.
struct LossLimits {
  float max_rotation_deg = 70.0f;  // |rx|, |ry|, |rz|; SFI_1's side views cover about ±45° of yaw
  float min_depth_ratio = 0.4f;    // tz over the training frame's tz: the face 2.5× smaller ...
  float max_depth_ratio = 2.5f;    // ... or 2.5× larger than when trained
};

// What the tracker does after it loses the face, when it has a way to find it
// again (MultiTracker::set_relocator).
struct RecoveryOptions {
  int relocate_every = 1;  // lost frames between detection attempts (detection costs ~30 ms)
  // Retrain G and x_ref at the re-detected face when the frame still does not
  // match the reference after this many relocated frames in a row, with the
  // normalized residual above `retrain_residual` (the face's appearance has
  // changed: a cut, new lighting) rather than just above lost_residual (which
  // an occluder also causes; retraining on it would learn the occluder).
  int retrain_after = 3;
  float retrain_residual = 1.0f;
};

struct TrackerOptions {
  int variant = 3;        // paper section 4; 3 SFIs is the most precise
  int iterations = 5;     // eq. 10 iterations per stage and frame (paper: 5)
  float alpha = 0.99f;    // reference update x_ref ← α·x_ref + (1−α)·x̂ (eq. 11)
  unsigned seed = 1;      // training-grid combinations
  PerturbationScale perturbation;  // training ranges (paper: ±20°, ±10.5%)
  // Also train each stage on the other groups' states with a zero target, so
  // that the pose model learns to ignore expressions and the expression models
  // to ignore what the pose stage left over (the paper trains each group alone).
  bool train_invariance = true;
  int invariance_states = 120;  // states per other group (training time grows with their square)
  // Brightness changes: zero-target training rows and/or a basis projected
  // out of every residual (train/photometric_options.h). Default: neither.
  PhotometricOptions photometric;
  // How G is regularized: A1 has far more columns than rows, so the plain fit
  // interpolates the training set; damping its small singular directions is
  // what makes G generalize to frames it has not seen.
  cca::RegressionOptions regression = default_regression();
  // success = 0 when the normalized SFI_1 residual (rms residual over the
  // reference's standard deviation; ~√2 for an unrelated image) exceeds this.
  float lost_residual = 0.9f;
  // ... or when fewer than this fraction of SFI_1 pixels can be sampled.
  float min_valid_fraction = 0.5f;
  LossLimits loss;
  RecoveryOptions recovery;

  static cca::RegressionOptions default_regression() {
    cca::RegressionOptions r;
    r.ridge = 1e-3;
    return r;
  }
  // Throws std::invalid_argument naming the offending field.
  void Check() const;
};

}  // namespace face
