#include "train/training_set.h"

#include "sfi/warp_avx2.h"
#include "train/photometric.h"
#include "sfi/sfi_sampler.h"
#include "train/training_grid.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace face {

StageTrainingSet stage_training_set(const FaceGeometry& geometry, const Camera& camera, const State& b0,
                                    const GreyView& frame, const StageSpec& spec, const SfiLayout& layout,
                                    std::span<const float> reference, const TrackerOptions& options,
                                    TrainingWarp warp, OwnRange own_range) {
  StageTrainingSet out;
  fill_stage_training_set(out, geometry, camera, b0, frame, spec, layout, reference, options, warp, own_range);
  return out;
}

void fill_stage_training_set(StageTrainingSet& out, const FaceGeometry& geometry, const Camera& camera,
                             const State& b0, const GreyView& frame, const StageSpec& spec, const SfiLayout& layout,
                             std::span<const float> reference, const TrackerOptions& options, TrainingWarp warp,
                             OwnRange own_range) {
  const int n = layout.pixel_count();
  if (static_cast<int>(reference.size()) != n)
    throw std::invalid_argument(layout.name + ": reference has " + std::to_string(reference.size()) +
                                " entries, the layout " + std::to_string(n) + " pixels");
  out.params.clear();
  std::vector<State> deltas;
  for (ParamGroup group : {ParamGroup::kPose, ParamGroup::kLowerFace, ParamGroup::kUpperFace}) {
    const bool own = std::find(spec.groups.begin(), spec.groups.end(), group) != spec.groups.end();
    if (!own && !options.train_invariance) continue;
    const std::vector<int> params = group_params(group);
    if (own) out.params.insert(out.params.end(), params.begin(), params.end());
    const int count = own ? group_training_count(group) : options.invariance_states;
    const float range = group == ParamGroup::kPose ? own_range.pose : own_range.animation;
    const PerturbationScale scale = own ? scaled(options.perturbation, range) : options.perturbation;
    const auto grid = training_perturbations(params, count, b0, geometry.face_width(), scale,
                                             options.seed + static_cast<unsigned>(group));
    deltas.insert(deltas.end(), grid.begin(), grid.end());
  }
  const int m = static_cast<int>(deltas.size()), p = static_cast<int>(out.params.size());
  // A brightness basis projected out of every residual (train/photometric.h)
  // takes the scalar warp; its zero-target rows come after the states'.
  const BrightnessTraining brightness(options.photometric, spec.sfi, layout, geometry.model());
  // Every entry is written below: a set of the same size keeps its memory.
  out.inputs.resize(m, n);
  out.outputs.resize(m, p);
  const bool project = options.photometric.normalize != PhotometricBasis::kNone;
  const bool simd = warp == TrainingWarp::kAuto && avx2_warp_available() && !project;
  // Residuals are warped a batch of rows at a time and then stored into the
  // column-major inputs, so that each store fills a whole cache line of a
  // column rather than touching one float of every column per state.
  constexpr int kBatch = 16;
  Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> batch(kBatch, n);
  PatchMaps maps;
  std::vector<float> sample(n), validity(n);
  std::vector<std::uint8_t> valid(n);
  for (int first = 0; first < m; first += kBatch) {
    const int count = std::min(kBatch, m - first);
    for (int b = 0; b < count; ++b) {
      const int row = first + b;
      patch_maps_at(geometry, camera, b0 + deltas[row], layout, maps);
      float* residual = batch.row(b).data();
      if (simd) {
        warp_sfi_avx2(layout, maps, frame, sample, valid);
        // r = (x − x_ref)·[valid] + 0, the + 0 turning the −0 of invalid
        // pixels into the scalar warp's +0: the same bits, and a loop
        // without branches or conditional loads, which the compiler vectorizes.
        for (int i = 0; i < n; ++i) validity[i] = valid[i];
        for (int i = 0; i < n; ++i) residual[i] = (sample[i] - reference[i]) * validity[i] + 0.0f;
      } else if (project) {
        brightness.residual(maps, frame, reference, sample, std::span<float>(residual, n));
      } else {
        warp_residual(layout, maps, frame, reference, sample, std::span<float>(residual, n));
      }
      for (int k = 0; k < p; ++k) out.outputs(row, k) = deltas[row][out.params[k]];
    }
    auto store = [&](auto rows) {
      for (int j = 0; j < n; ++j) {
        float* column = &out.inputs(first, j);
        for (int b = 0; b < rows; ++b) column[b] = batch(b, j);
      }
    };
    if (count == kBatch)
      store(std::integral_constant<int, kBatch>{});  // unrolled: the row count is known
    else
      store(count);
  }
  out.brightness = brightness.factored_rows(reference, options.seed + 0x11a7U + static_cast<unsigned>(spec.sfi), p);
}

}  // namespace face
