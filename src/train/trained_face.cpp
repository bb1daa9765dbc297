#include "train/trained_face.h"

#include "train/region_visibility.h"
#include "train/training_set.h"

#include <chrono>
#include <span>
#include <stdexcept>

namespace face {

namespace {

// The pixels of `layout` whose surface faced the camera at b less squarely than `min_facing`.
std::vector<int> obliquely_seen_pixels(const FaceGeometry& geometry, const State& b, const SfiLayout& layout,
                                       float min_facing) {
  std::vector<int> out;
  if (min_facing <= 0) return out;
  const std::vector<float> facing = pixel_facing(geometry, b, layout);
  for (int i = 0; i < layout.pixel_count(); ++i)
    if (facing[static_cast<std::size_t>(i)] < min_facing) out.push_back(i);
  return out;
}

// Zero columns of every training row, brightness rows included: the fit
// gives those pixels zero rows of G, so that tracking ignores them.
void leave_out_pixels(StageTrainingSet& set, std::span<const int> pixels) {
  for (int i : pixels) {
    set.inputs.col(i).setZero();
    set.brightness.basis.col(i).setZero();
  }
}

}  // namespace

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
    const std::vector<int> oblique = obliquely_seen_pixels(geometry, b0, layout, options.min_training_facing);
    fill_stage_training_set(set, geometry, camera, b0, frame, spec, layout, reference, options);
    leave_out_pixels(set, oblique);
    LinearStage stage{spec.sfi, set.params, {}, {}};
    stage.regression = cca::fit_regression(set.inputs, set.outputs, set.brightness, options.regression);
    if (options.refinement.enabled()) {
      fill_stage_training_set(set, geometry, camera, b0, frame, spec, layout, reference, options, TrainingWarp::kAuto,
                              {options.refinement.scale, options.refinement.animation_scale});
      leave_out_pixels(set, oblique);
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
