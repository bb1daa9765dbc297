// Training costs (issue 17): all models of a variant with each regression
// solver, and, for the default (variant 3 with invariance training), each
// stage's training-set warps and its fit on its own, per solver.
#include "fixture.h"

#include "cca/regression.h"
#include "train/stages.h"
#include "train/trained_face.h"
#include "track/tracker.h"
#include "train/training_set.h"

#include <benchmark/benchmark.h>

#include <string>

namespace {

using namespace face;
using microbench::Fixture;

// range(1) of the solver benchmarks.
constexpr cca::RegressionSolver kSolvers[] = {cca::RegressionSolver::kSpectral,
                                               cca::RegressionSolver::kAuto};

struct StageData {
  StageSpec spec;
  std::vector<float> reference;
};

// The default variant's stage `k` and its x_ref.
StageData stage_data(int k) {
  Fixture& f = Fixture::get();
  const StageSpec spec = variant_stages(TrackerOptions{}.variant).at(k);
  const TrainedFace face = train_face(f.geometry, f.camera, f.b0, f.frame, TrackerOptions{}, *f.layouts);
  return {spec, face.reference[static_cast<int>(spec.sfi)]};
}

// Args: variant, solver (0 spectral, 1 auto: the default).
void BM_Training(benchmark::State& state) {
  Fixture& f = Fixture::get();
  TrackerOptions options;
  options.variant = static_cast<int>(state.range(0));
  options.regression.solver = kSolvers[state.range(1)];
  for (auto _ : state) {
    Tracker tracker(f.geometry, f.camera, f.b0, f.frame, options, f.layouts);
    benchmark::DoNotOptimize(tracker.state().data());
  }
  state.SetLabel("variant " + std::to_string(options.variant) + ", all models, solver " +
                 cca::regression_solver_name(options.regression.solver));
}

// Args: stage of the default variant, warp (0 scalar, 1 auto).
void BM_TrainingSet(benchmark::State& state) {
  Fixture& f = Fixture::get();
  const StageData data = stage_data(static_cast<int>(state.range(0)));
  const SfiLayout& layout = (*f.layouts)[data.spec.sfi];
  const TrainingWarp warp = state.range(1) ? TrainingWarp::kAuto : TrainingWarp::kScalar;
  Eigen::Index rows = 0;
  for (auto _ : state) {
    const StageTrainingSet set = stage_training_set(f.geometry, f.camera, f.b0, grey_view(f.frame), data.spec,
                                                    layout, data.reference, TrackerOptions{}, warp);
    rows = set.inputs.rows();
    benchmark::DoNotOptimize(set.inputs.data());
  }
  state.SetLabel(layout.name + ", " + std::to_string(rows) + " states, " + (state.range(1) ? "auto" : "scalar") +
                 " warp");
}

// Args: stage of the default variant, solver (0 spectral, 1 auto).
void BM_FitRegression(benchmark::State& state) {
  Fixture& f = Fixture::get();
  const StageData data = stage_data(static_cast<int>(state.range(0)));
  const SfiLayout& layout = (*f.layouts)[data.spec.sfi];
  const StageTrainingSet set = stage_training_set(f.geometry, f.camera, f.b0, grey_view(f.frame), data.spec,
                                                  layout, data.reference, TrackerOptions{});
  cca::RegressionOptions options = TrackerOptions{}.regression;
  options.solver = kSolvers[state.range(1)];
  for (auto _ : state) benchmark::DoNotOptimize(cca::fit_regression(set.inputs, set.outputs, options).G.data());
  state.SetLabel(layout.name + " " + std::to_string(set.inputs.rows()) + "x" + std::to_string(set.inputs.cols()) +
                 ", solver " + cca::regression_solver_name(options.solver));
}

BENCHMARK(BM_Training)->ArgsProduct({{1, 2, 3}, {0, 1}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TrainingSet)->ArgsProduct({{0, 1, 2}, {0, 1}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FitRegression)->ArgsProduct({{0, 1, 2}, {0, 1}})->Unit(benchmark::kMillisecond);

}  // namespace
