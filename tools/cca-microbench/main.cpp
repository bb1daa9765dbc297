// cca-microbench: per-function CPU costs of the tracker's hot paths (Google
// Benchmark): the host step (patch maps), the warp, the fused warp + residual,
// the r·G product, one tracked frame, and training. Figures go to docs/.
#include "model/face_geometry.h"
#include "model/model_locator.h"
#include "model/wfm_parser.h"
#include "track/sfi_sampler.h"
#include "track/tracker.h"

#include <benchmark/benchmark.h>
#include <opencv2/imgproc.hpp>

namespace {

using namespace face;

struct Fixture {
  CandideModel model = load_wfm(locate_model(""));
  FaceGeometry geometry{model, {}};
  std::shared_ptr<const SfiLayouts> layouts = SfiLayouts::build(model);
  cv::Mat frame;
  Camera camera = Camera::default_for(360, 288);
  State b0 = State::Zero();

  Fixture() {
    // A textured frame; the face covers about 130 px like the paper's video.
    frame.create(288, 360, CV_8UC1);
    cv::RNG rng(1);
    rng.fill(frame, cv::RNG::UNIFORM, 0, 256);
    cv::GaussianBlur(frame, frame, {0, 0}, 1.5);
    b0[kTz] = 3.4f;
  }
  static Fixture& get() {
    static Fixture f;
    return f;
  }
};

void BM_PatchMaps(benchmark::State& state) {
  Fixture& f = Fixture::get();
  const SfiLayout& layout = (*f.layouts)[SfiKind(state.range(0))];
  PatchMaps maps;
  for (auto _ : state) {
    patch_maps_at(f.geometry, f.camera, f.b0, layout, maps);
    benchmark::DoNotOptimize(maps.table.data());
  }
  state.SetLabel(layout.name);
}

void BM_Warp(benchmark::State& state) {
  Fixture& f = Fixture::get();
  const SfiLayout& layout = (*f.layouts)[SfiKind(state.range(0))];
  PatchMaps maps;
  patch_maps_at(f.geometry, f.camera, f.b0, layout, maps);
  std::vector<float> x(layout.pixel_count());
  std::vector<std::uint8_t> valid(layout.pixel_count());
  for (auto _ : state) benchmark::DoNotOptimize(warp_sfi(layout, maps, grey_view(f.frame), x, valid));
  state.SetLabel(layout.name + " " + std::to_string(layout.pixel_count()) + " px");
  state.SetItemsProcessed(state.iterations() * layout.pixel_count());
}

void BM_WarpResidual(benchmark::State& state) {
  Fixture& f = Fixture::get();
  const SfiLayout& layout = (*f.layouts)[SfiKind(state.range(0))];
  PatchMaps maps;
  patch_maps_at(f.geometry, f.camera, f.b0, layout, maps);
  std::vector<float> ref(layout.pixel_count(), 0.5f), x(layout.pixel_count()), r(layout.pixel_count());
  for (auto _ : state) benchmark::DoNotOptimize(warp_residual(layout, maps, grey_view(f.frame), ref, x, r));
  state.SetLabel(layout.name + " " + std::to_string(layout.pixel_count()) + " px");
  state.SetItemsProcessed(state.iterations() * layout.pixel_count());
}

void BM_ResidualTimesG(benchmark::State& state) {
  Fixture& f = Fixture::get();
  const SfiLayout& layout = (*f.layouts)[SfiKind(state.range(0))];
  const int p = static_cast<int>(state.range(1));
  cca::RegressionModel model;
  model.G = Eigen::MatrixXf::Random(layout.pixel_count(), p);
  model.input_mean = Eigen::RowVectorXf::Zero(layout.pixel_count());
  model.output_mean = Eigen::RowVectorXf::Zero(p);
  const Eigen::RowVectorXf r = Eigen::RowVectorXf::Random(layout.pixel_count());
  for (auto _ : state) benchmark::DoNotOptimize(model.predict(r).data());
  state.SetLabel(layout.name + " x " + std::to_string(p));
}

void BM_TrackFrame(benchmark::State& state) {
  Fixture& f = Fixture::get();
  TrackerOptions options;
  options.variant = static_cast<int>(state.range(0));
  Tracker tracker(f.geometry, f.camera, f.b0, f.frame, options, f.layouts);
  for (auto _ : state) benchmark::DoNotOptimize(tracker.track(f.frame).state.data());
  state.SetLabel("variant " + std::to_string(options.variant) + ", 5 iterations per stage");
  state.SetItemsProcessed(state.iterations());
}

void BM_Training(benchmark::State& state) {
  Fixture& f = Fixture::get();
  TrackerOptions options;
  options.variant = static_cast<int>(state.range(0));
  for (auto _ : state) {
    Tracker tracker(f.geometry, f.camera, f.b0, f.frame, options, f.layouts);
    benchmark::DoNotOptimize(tracker.state().data());
  }
  state.SetLabel("variant " + std::to_string(options.variant) + ", all models");
}

BENCHMARK(BM_PatchMaps)->DenseRange(0, 2);
BENCHMARK(BM_Warp)->DenseRange(0, 2);
BENCHMARK(BM_WarpResidual)->DenseRange(0, 2);
BENCHMARK(BM_ResidualTimesG)->Args({0, 6})->Args({1, 5})->Args({2, 4});
BENCHMARK(BM_TrackFrame)->DenseRange(1, 3)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Training)->DenseRange(1, 3)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
