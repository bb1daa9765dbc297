#include "track/trained_face.h"

#include "track/photometric.h"
#include "track/training_grid.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>

namespace face {

TrainedFace train_face(const FaceGeometry& geometry, const Camera& camera, const State& b0,
                       const cv::Mat& first_grey, const TrackerOptions& options, const SfiLayouts& layouts) {
  const auto start = std::chrono::steady_clock::now();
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
    LinearStage stage{spec.sfi, {}, {}};
    std::vector<State> deltas;
    for (ParamGroup group : {ParamGroup::kPose, ParamGroup::kLowerFace, ParamGroup::kUpperFace}) {
      const bool own = std::find(spec.groups.begin(), spec.groups.end(), group) != spec.groups.end();
      if (!own && !options.train_invariance) continue;
      const std::vector<int> params = group_params(group);
      if (own) stage.params.insert(stage.params.end(), params.begin(), params.end());
      const int count = own ? group_training_count(group) : options.invariance_states;
      const auto grid = training_perturbations(params, count, b0, geometry.face_width(), options.perturbation,
                                               options.seed + static_cast<unsigned>(group));
      deltas.insert(deltas.end(), grid.begin(), grid.end());
    }
    const int m = static_cast<int>(deltas.size()), p = static_cast<int>(stage.params.size());
    Eigen::MatrixXf inputs(m, n);   // A1: residual rows (0 at invalid pixels)
    Eigen::MatrixXd outputs(m, p);  // A2: Δb rows
    std::vector<float> sample(n), residual(n);
    const BrightnessTraining brightness(options.photometric, spec.sfi, layout, geometry.model());
    for (int row = 0; row < m; ++row) {
      patch_maps_at(geometry, camera, b0 + deltas[row], layout, maps);
      brightness.residual(maps, frame, reference, sample, residual);
      inputs.row(row) = Eigen::Map<const Eigen::RowVectorXf>(residual.data(), n);
      for (int k = 0; k < p; ++k) outputs(row, k) = deltas[row][stage.params[k]];
    }
    brightness.append_rows(reference, options.seed + 0x11a7U + static_cast<unsigned>(spec.sfi), inputs, outputs);
    stage.regression = cca::fit_regression(inputs, outputs, options.regression);
    out.stages.push_back(std::move(stage));
  }
  out.training_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace face
