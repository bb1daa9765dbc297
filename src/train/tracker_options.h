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

// The loss test's regions (sfi/sfi_regions.h): a region matches when x there
// is still x_ref seen under some gain and offset, i.e. when their correlation
// is high; light keeps it (it changes gain and offset, smoothly across the
// face), an occluder or a lost face breaks it. docs/TRACKING.md ("Losing the
// face") has the figures the defaults come from.
struct RegionLossOptions {
  bool enabled = true;             // false: the regions are not judged (only the global residual)
  // Below it a region mismatches: covered regions fell to −0.1–0.5, lit ones
  // kept ≥ 0.77 in LossRecovery's lit-occluder test with damped steps and
  // the refinement (≥ 0.45 with full steps, whose oscillation lit frames
  // shake: 0.4 then; docs/TRACKING.md, "Refinement").
  float min_correlation = 0.5f;
  // x_ref follows the frame (eq. 11) only where every judged region correlates
  // at least this: an occluder creeping in must not be learned before it is
  // large enough to mark the frame lost.
  float min_update_correlation = 0.5f;
  // Below it a region is covered: an occluder takes a region's correlation to
  // about 0 (0.02–0.32 in the photo hard case), light and noise alone keep it
  // at ≥ 0.45 (both measured with the region as one, before its cells; the
  // pooled correlation judged now is at least that). A frame with a covered
  // region beside matching ones is partly hidden, which
  // RecoveryOptions::retrain_after_partial is for.
  float covered_correlation = 0.3f;
  // A region also mismatches when its correlation falls more than this below
  // its own level over the last trusted frames (an exponential average at
  // `baseline_rate` per frame; started again after a retrain): an
  // occluder that the track partly follows takes well-matching regions from
  // ~0.9 to 0.55–0.65 at once, light and expressions move them slowly
  // (docs/TRACKING.md, "Brightness rows by default").
  float max_drop = 0.25f;
  float baseline_rate = 0.1f;
  float min_contrast = 0.02f;      // x_ref std (grey levels / 255) below which noise decides a region's correlation: not judged
  int min_pixels = 50;             // valid pixels below which a region is not judged
  // Beyond this |yaw| SFI_1's side panels (its outer region columns, each half
  // of the face seen from 45°) are not judged: the half turned away is seen
  // nearly edge on there, and lit frames at 19–34° of yaw were marked lost.
  float side_panel_max_yaw_deg = 15.0f;
  // A region whose surface faced the camera at the training pose less
  // squarely than this (train/region_visibility.h: mean |cos| of the viewing
  // angle) is not judged until the next training; x_ref still follows a
  // frame only where it matches too (TrackedFrame::worst_update_correlation).
  // From a frontal start every SFI_1 region is at 0.60–0.69; from a start at
  // 23° yaw the far half's are at 0.32–0.45 (the near half's 0.79–0.85), and
  // they matched later views at 0.1–0.3 while the track was within 1–2%:
  // judged, 196–267 of 600 frames were marked lost (docs/TRACKING.md,
  // "A start at a turned head"). 0: judge every region.
  float min_training_visibility = 0.45f;
  // The same for the view of the frame being judged: a region the tracked
  // state sees less squarely than this holds a smeared view of what x_ref saw
  // squarely. Judged, they marked 46 frames of the procedural ±35° sequences
  // lost at 26–35° of yaw while the track was within 0.5–3.7% (2 now;
  // docs/TRACKING.md, "Regions seen obliquely now"). Checked only on a frame
  // whose regions mismatch (the visibility costs 1.7 µs). 0: judge them.
  float min_current_visibility = 0.45f;
  // A model that saw some region less squarely than min_training_visibility
  // is trained again on the first frame tracked in place, with 95% of SFI_1
  // in the frame, that sees every region at least this squarely: a turned
  // start, once the head comes round, gets a model of the whole face. 0: never.
  float reanchor_visibility = 0.55f;
};

// What the tracker does after it loses the face, when it has a way to find it
// again (MultiTracker::set_relocator).
struct RecoveryOptions {
  int relocate_every = 1;  // lost frames between detection attempts (detection costs ~30 ms)
  // Lost frames in a row that restart from the last trusted state; later ones
  // go on from where the previous frame ended, untrusted, so that a face that
  // moved while it was hidden is followed back (from a stale state the few
  // iterations of one frame may not reach it).
  int hold_frames = 10;
  // Retrain G and x_ref at the re-detected face when the frame still does not
  // match the reference after this many relocated frames in a row, with the
  // normalized residual above `retrain_residual` (the face's appearance has
  // changed: a cut, new lighting) rather than just above lost_residual (which
  // an occluder also causes; retraining on it would learn the occluder).
  int retrain_after = 3;
  // ... but after this many when the frame's SFI_1 regions partly match and
  // are partly covered (RegionLossOptions::covered_correlation): that is what
  // an occluder looks like, and light keeps the whole residual
  // above retrain_residual, so a few frames under it were retrained on it
  // (the photo hard case of docs/TRACKING.md: 28 frames to re-track). A
  // changed face matches in every region or in none; one that lasts this long
  // is learned anyway, whatever covers it.
  int retrain_after_partial = 30;
  float retrain_residual = 1.0f;
};

// A second G per stage, trained like the first on the same states but with
// the stage's own perturbations `scale` times as large, which the stage's
// iterations from `from_iteration` on use. The first G is fitted over the
// whole training range, where residuals saturate, so near the answer it
// overshoots; the refinement's gain there is near 1. With it the mean error
// of the synthetic suites drops by a third to a half (docs/TRACKING.md,
// "Refinement"); training takes 1.9× as long.
struct RefinementOptions {
  float scale = 0.15f;     // of the pose ranges; 0: no refinement (one G per stage, as the paper)
  // Of the animation units' ranges: what two damped G iterations leave of a
  // fast expression change is larger than of a head motion (0.15 read the
  // units worse than one G; tuned on seeds 5 and 6, docs/TRACKING.md).
  float animation_scale = 0.5f;
  int from_iteration = 2;  // a stage's iterations 0 .. from_iteration − 1 use the first G
  // The refinement's ridge (cca::RegressionOptions::ridge; G's is
  // TrackerOptions::regression's): its small displacements give small
  // residuals beside the brightness rows', and G's 1e-3 damps the directions
  // that tell them apart (held-out error near the answer 0.31 against 0.14
  // for the pose stage with the rows).
  double ridge = 1e-4;
  bool enabled() const { return scale > 0.0f; }
};

struct TrackerOptions {
  int variant = 3;        // paper section 4; 3 SFIs is the most precise
  int iterations = 5;     // eq. 10 iterations per stage and frame (paper: 5)
  float alpha = 0.99f;    // reference update x_ref ← α·x_ref + (1−α)·x̂ (eq. 11)
  // Fractions of the regression's Δb taken at each stage's first iteration
  // and at the later ones (eq. 10 takes all of it: 1 and 1). G's local gain
  // JᵀG on a moving face is 2–4 and beyond the training's ±20° of yaw above
  // 5 (measured along sequences): full steps overshoot, the iterations
  // oscillate, and float rounding grows into tracks of two backends 15–20%
  // of the face width apart. Steps of 0.4 keep gains below 5 contracting
  // (|1 − 0.4·g| < 1); the lag this leaves on fast motion is what
  // motion_prediction and the refinement take back. docs/TRACKING.md
  // ("Conditioning") has the figures.
  float first_step = 0.4f;
  float step = 0.4f;
  // The eyes-and-brows stage's (SFI_2, variants 2 and 3) fraction at every
  // iteration; 0: as above. Its G reads a closing lid at a fraction of the closure, so damped
  // steps leave blinks half read: 1 reads them more fully (talking face: 59
  // blinks found against dlib's 59, 44 with 0.4), but the stage's output
  // then moves more from frame to frame, and two backends' tracks part more
  // easily on a sequence whose mouth is misread (docs/TRACKING.md, "Blinks
  // and the eyes' step"). So it is not the default.
  float eyes_step = 0.0f;
  // A second G per stage for the iterations near the answer (RefinementOptions).
  RefinementOptions refinement;
  // Each frame starts at the last state plus this fraction of the pose's
  // change over the last frame (0: at the last state, as the paper), after
  // two frames in a row tracked in place (successful, not relocated), or a
  // relocation and the redetection after it; damped steps otherwise lag a
  // moving head.
  float motion_prediction = 0.5f;
  unsigned seed = 1;      // training-grid combinations
  // Pixels whose surface faced the camera at b0 less squarely than this
  // (|cos| of the viewing angle, train/region_visibility.h) are left out of
  // training, so G gives them no weight: x_ref holds a smeared view of them,
  // which a squarer view later contradicts. It matters from a turned start
  // (23° of yaw: 1068 of SFI_1's 4720 pixels; ±35° sequences 1.2–1.6% →
  // 0.7–1.1% of the face width); a frontal start loses a few contour pixels.
  // 0: every pixel counts.
  float min_training_facing = 0.3f;
  PerturbationScale perturbation;  // training ranges (paper: ±20°, ±10.5%)
  // Also train each stage on the other groups' states with a zero target, so
  // that the pose model learns to ignore expressions and the expression models
  // to ignore what the pose stage left over (the paper trains each group alone).
  bool train_invariance = true;
  int invariance_states = 120;  // states per other group (training time grows with their square)
  // Brightness changes: zero-target training rows and/or a basis projected
  // out of every residual (train/photometric_options.h). Default: the rows
  // (gradient changes), no projection.
  PhotometricOptions photometric;
  // How G is regularized: A1 has far more columns than rows, so the plain fit
  // interpolates the training set; damping its small singular directions is
  // what makes G generalize to frames it has not seen.
  cca::RegressionOptions regression = default_regression();
  // success = 0 when the normalized SFI_1 residual (rms residual over the
  // reference's standard deviation; ~√2 for an unrelated image) exceeds this.
  // A change of light alone takes it past 1 (x_ref follows light slowly), so
  // it is only the backstop of the region test (`regions`), which light does
  // not fool: 0.9 before it, which marked lit frames lost.
  float lost_residual = 1.3f;
  // ... or when any region of SFI_1 no longer matches its reference.
  RegionLossOptions regions;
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
