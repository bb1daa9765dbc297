#pragma once
// The training data of one stage (paper section 3.2): the residuals
// r = W(g(b0 + Δb), Y0) − x_ref of the perturbed states around b0 and their
// Δb, one state per row. train_face (train/trained_face.h) fits G on it.

#include "geometry/camera.h"
#include "model/face_geometry.h"
#include "sfi/warp.h"
#include "train/stages.h"
#include "train/tracker_options.h"

#include "cca/low_rank_rows.h"

#include <Eigen/Core>

#include <span>
#include <vector>

namespace face {

struct StageTrainingSet {
  std::vector<int> params;  // the state entries the stage updates, in the order of outputs' columns
  Eigen::MatrixXf inputs;   // m × n residual rows, 0 at invalid pixels (A1)
  Eigen::MatrixXd outputs;  // m × p Δb rows of those entries (A2)
  // The brightness rows below them (train/photometric.h), factored, with
  // zero targets: A1 and A2 as the fit sees them are these stacked.
  cca::LowRankRows brightness;
};

// How the training states are warped. The AVX2 warp gives the scalar warp's
// values bit for bit (sfi/warp_avx2.h), so both give the same training set.
enum class TrainingWarp {
  kAuto,    // AVX2 where the CPU has it, else scalar
  kScalar,  // sfi/warp.h only (the reference)
};

// The states: the stage's own groups (group_training_count states each) and,
// with options.train_invariance, every other group (options.invariance_states
// each) with its Δb entries outside `params`, so with a zero target.
// `reference` is x_ref of the stage's SFI (layout.pixel_count() entries).
// How much of the training ranges a stage's own groups are perturbed over:
// less than all for a refinement's training (RefinementOptions); the other
// groups' stay whole, since what the stage must learn to ignore is as large
// as ever.
struct OwnRange {
  float pose = 1.0f;
  float animation = 1.0f;  // both animation groups
};

StageTrainingSet stage_training_set(const FaceGeometry& geometry, const Camera& camera, const State& b0,
                                    const GreyView& frame, const StageSpec& spec, const SfiLayout& layout,
                                    std::span<const float> reference, const TrackerOptions& options,
                                    TrainingWarp warp = TrainingWarp::kAuto, OwnRange own_range = {});
// The same into `out`, whose memory is kept where the sizes match (every
// entry is overwritten): a worker training face after face reuses its sets.
void fill_stage_training_set(StageTrainingSet& out, const FaceGeometry& geometry, const Camera& camera,
                             const State& b0, const GreyView& frame, const StageSpec& spec, const SfiLayout& layout,
                             std::span<const float> reference, const TrackerOptions& options,
                             TrainingWarp warp = TrainingWarp::kAuto, OwnRange own_range = {});

}  // namespace face
