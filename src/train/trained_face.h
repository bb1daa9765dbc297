#pragma once
// Training on the first frame (paper section 3.2), on the host with Eigen: the
// reference SFIs x_ref = W(g(b0), Y0) and, for each stage of the variant, the
// regression matrix G learned from perturbed states around b0.

#include "cca/regression.h"
#include "geometry/camera.h"
#include "model/face_geometry.h"
#include "sfi/sfi_sampler.h"
#include "train/region_visibility.h"
#include "train/stages.h"
#include "train/tracker_options.h"
#include "train/training_set.h"

#include <opencv2/core.hpp>

#include <array>
#include <vector>

namespace face {

// One trained stage: an SFI, the state entries it updates, G, and the
// refinement's G for the iterations near the answer (RefinementOptions;
// empty without one).
struct LinearStage {
  SfiKind sfi;
  std::vector<int> params;
  cca::RegressionModel regression;
  cca::RegressionModel refinement;
  bool has_refinement() const { return refinement.G.size() != 0; }
  const cca::RegressionModel& model(bool refine) const { return refine ? refinement : regression; }
};

struct TrainedFace {
  std::vector<LinearStage> stages;
  std::array<std::vector<float>, kSfiKindCount> reference;  // x_ref per SFI; empty when unused
  RegionVisibility pose_regions_seen = fully_seen_regions();  // SFI_1's regions at b0 (train/region_visibility.h)
  double training_seconds = 0;
};

// train_face's training matrices, kept for the next face: one set per SFI,
// whose sizes repeat from face to face, so that a thread training many faces
// allocates them (~27 MB that the OS zero-fills page by page) once, not per face.
struct TrainingScratch {
  std::array<StageTrainingSet, kSfiKindCount> per_sfi;
};

// Throws std::invalid_argument when too little of the initial face can be
// sampled. Without `scratch` the matrices are the call's own.
TrainedFace train_face(const FaceGeometry& geometry, const Camera& camera, const State& b0,
                       const cv::Mat& first_grey, const TrackerOptions& options, const SfiLayouts& layouts,
                       TrainingScratch* scratch = nullptr);

}  // namespace face
