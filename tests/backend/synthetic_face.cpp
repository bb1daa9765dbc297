#include "synthetic_face.h"

#include "train/stages.h"

#include <random>

namespace face::testing {

TrainedFace synthetic_face(int variant, const SfiLayouts& layouts, const FaceGeometry& geometry, const Camera& camera,
                           const State& b0, const cv::Mat& first_grey, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  TrainedFace face;
  PatchMaps maps;
  for (const StageSpec& spec : variant_stages(variant)) {
    const SfiLayout& layout = layouts[spec.sfi];
    const int n = layout.pixel_count();
    LinearStage stage{spec.sfi, {}, {}, {}};
    for (ParamGroup g : spec.groups) {
      const auto p = group_params(g);
      stage.params.insert(stage.params.end(), p.begin(), p.end());
    }
    const int p = static_cast<int>(stage.params.size());
    // The stage's G and a refinement as trained ones have (TrackerOptions::refinement).
    for (cca::RegressionModel* model : {&stage.regression, &stage.refinement}) {
      model->G.resize(n, p);
      for (Eigen::Index j = 0; j < p; ++j)
        for (Eigen::Index i = 0; i < n; ++i) model->G(i, j) = normal(rng) * 0.05f;
      model->input_mean.resize(n);
      for (Eigen::Index i = 0; i < n; ++i) model->input_mean[i] = 0.01f * normal(rng);
      model->output_mean.resize(p);
      for (Eigen::Index j = 0; j < p; ++j) model->output_mean[j] = 0.1f * normal(rng);
    }
    face.stages.push_back(std::move(stage));
    auto& reference = face.reference[static_cast<int>(spec.sfi)];
    if (reference.empty()) {
      reference.resize(n);
      std::vector<std::uint8_t> valid(n);
      patch_maps_at(geometry, camera, b0, layout, maps);
      warp_sfi(layout, maps, grey_view(first_grey), reference, valid);
    }
  }
  return face;
}

}  // namespace face::testing
