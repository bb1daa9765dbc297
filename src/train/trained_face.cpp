#include "train/trained_face.h"

#include "train/training_set.h"

#include <chrono>
#include <stdexcept>

namespace face {

TrainedFace train_face(const FaceGeometry& geometry, const Camera& camera, const State& b0,
                       const cv::Mat& first_grey, const TrackerOptions& options, const SfiLayouts& layouts,
                       TrainingScratch* scratch) {
  const auto start = std::chrono::steady_clock::now();
  TrainingScratch own;
  TrainingScratch& sets = scratch ? *scratch : own;
  const GreyView frame = grey_view(first_grey);
  TrainedFace out;
  PatchMaps maps;
  for (const StageSpec& spec : variant_stages(options.variant)) {
    const SfiLayout& layout = layouts[spec.sfi];
    const int n = layout.pixel_count();
    auto& reference = out.reference[static_cast<int>(spec.sfi)];
    if (reference.empty()) {  // x_ref = W(g(b0), Y0), eq. 3
      reference.resize(n);
      std::vector<std::uint8_t> valid(n);
      patch_maps_at(geometry, camera, b0, layout, maps);
      const int valid_count = warp_sfi(layout, maps, frame, reference, valid);
      if (static_cast<float>(valid_count) < static_cast<float>(n) * options.min_valid_fraction)
        throw std::invalid_argument(layout.name + ": only " + std::to_string(valid_count) + " of " + std::to_string(n) +
                                    " pixels of the initial face lie in the frame and face the camera");
    }
    StageTrainingSet& set = sets.per_sfi[static_cast<int>(spec.sfi)];
    fill_stage_training_set(set, geometry, camera, b0, frame, spec, layout, reference, options);
    LinearStage stage{spec.sfi, set.params, {}, {}};
    stage.regression = cca::fit_regression(set.inputs, set.outputs, set.brightness, options.regression);
    if (options.refinement.enabled()) {
      fill_stage_training_set(set, geometry, camera, b0, frame, spec, layout, reference, options, TrainingWarp::kAuto,
                              {options.refinement.scale, options.refinement.animation_scale});
      cca::RegressionOptions regression = options.regression;
      regression.ridge = options.refinement.ridge;
      stage.refinement = cca::fit_regression(set.inputs, set.outputs, set.brightness, regression);
    }
    out.stages.push_back(std::move(stage));
  }
  out.pose_regions_seen = region_visibility(geometry, b0, layouts[SfiKind::kPose]);
  out.training_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace face
