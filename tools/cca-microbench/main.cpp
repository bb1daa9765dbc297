// cca-microbench: per-function CPU costs of the tracker's hot paths (Google
// Benchmark): the host step (patch maps), the warp, the fused warp + residual,
// the r·G product, one tracked frame, and training (training_bench.cpp), each of the per-pixel
// ones scalar and, where the CPU has it, AVX2 (sfi/warp_avx2.h). Figures go
// to docs/.
#include "fixture.h"

#include "backend/cpu_backend.h"
#include "backend/thread_pool.h"
#include "model/face_geometry.h"
#include "sfi/sfi_sampler.h"
#include "sfi/warp_avx2.h"
#include "track/tracker.h"
#include "train/region_visibility.h"

#include <benchmark/benchmark.h>

namespace {

using namespace face;
using microbench::Fixture;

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

using WarpFunction = int (*)(const SfiLayout&, const PatchMaps&, const GreyView&, std::span<float>,
                             std::span<std::uint8_t>);

void warp_benchmark(benchmark::State& state, WarpFunction warp) {
  Fixture& f = Fixture::get();
  const SfiLayout& layout = (*f.layouts)[SfiKind(state.range(0))];
  PatchMaps maps;
  patch_maps_at(f.geometry, f.camera, f.b0, layout, maps);
  std::vector<float> x(layout.pixel_count());
  std::vector<std::uint8_t> valid(layout.pixel_count());
  for (auto _ : state) benchmark::DoNotOptimize(warp(layout, maps, grey_view(f.frame), x, valid));
  state.SetLabel(layout.name + " " + std::to_string(layout.pixel_count()) + " px");
  state.SetItemsProcessed(state.iterations() * layout.pixel_count());
}

void BM_Warp(benchmark::State& state) { warp_benchmark(state, &warp_sfi); }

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

bool skip_without_avx2(benchmark::State& state) {
  if (avx2_warp_available()) return false;
  state.SkipWithError("no AVX2 + FMA on this CPU");
  return true;
}

void BM_WarpAvx2(benchmark::State& state) {
  if (!skip_without_avx2(state)) warp_benchmark(state, &warp_sfi_avx2);
}

// A stage's regression with random G, for the r·G benchmarks.
cca::RegressionModel random_regression(int n, int p) {
  cca::RegressionModel model;
  model.G = Eigen::MatrixXf::Random(n, p);
  model.input_mean = Eigen::RowVectorXf::Zero(n);
  model.output_mean = Eigen::RowVectorXf::Zero(p);
  return model;
}

// What one solve costs on the scalar path: warp + residual, then Eigen's r·G.
void BM_SolveScalar(benchmark::State& state) {
  Fixture& f = Fixture::get();
  const SfiLayout& layout = (*f.layouts)[SfiKind(state.range(0))];
  const int n = layout.pixel_count();
  const cca::RegressionModel model = random_regression(n, static_cast<int>(state.range(1)));
  PatchMaps maps;
  patch_maps_at(f.geometry, f.camera, f.b0, layout, maps);
  std::vector<float> ref(n, 0.5f), x(n), r(n);
  for (auto _ : state) {
    warp_residual(layout, maps, grey_view(f.frame), ref, x, r);
    benchmark::DoNotOptimize(model.predict(Eigen::Map<const Eigen::RowVectorXf>(r.data(), n)).data());
  }
  state.SetLabel(layout.name + " x " + std::to_string(state.range(1)));
  state.SetItemsProcessed(state.iterations() * n);
}

// The same solve on the AVX2 path: warp, residual and r·G fused.
void BM_SolveAvx2Fused(benchmark::State& state) {
  if (skip_without_avx2(state)) return;
  Fixture& f = Fixture::get();
  const SfiLayout& layout = (*f.layouts)[SfiKind(state.range(0))];
  const int n = layout.pixel_count(), p = static_cast<int>(state.range(1));
  const cca::RegressionModel model = random_regression(n, p);
  PatchMaps maps;
  patch_maps_at(f.geometry, f.camera, f.b0, layout, maps);
  std::vector<float> ref(n, 0.5f), out(p);
  for (auto _ : state)
    benchmark::DoNotOptimize(warp_residual_times_g_avx2(layout, maps, grey_view(f.frame), ref, model.G, out));
  state.SetLabel(layout.name + " x " + std::to_string(p));
  state.SetItemsProcessed(state.iterations() * n);
}

void BM_ResidualTimesG(benchmark::State& state) {
  Fixture& f = Fixture::get();
  const SfiLayout& layout = (*f.layouts)[SfiKind(state.range(0))];
  const int p = static_cast<int>(state.range(1));
  const cca::RegressionModel model = random_regression(layout.pixel_count(), p);
  const Eigen::RowVectorXf r = Eigen::RowVectorXf::Random(layout.pixel_count());
  for (auto _ : state) benchmark::DoNotOptimize(model.predict(r).data());
  state.SetLabel(layout.name + " x " + std::to_string(p));
}

// Args: variant, and the CPU backend's SIMD (0 scalar, 1 AVX2); one thread.
void BM_TrackFrame(benchmark::State& state) {
  Fixture& f = Fixture::get();
  TrackerOptions options;
  options.variant = static_cast<int>(state.range(0));
  CpuBackendOptions cpu;
  cpu.threads = 1;
  cpu.simd = state.range(1) ? CpuSimd::kOn : CpuSimd::kOff;
  if (cpu.simd == CpuSimd::kOn && skip_without_avx2(state)) return;
  auto backend = std::make_unique<CpuBackend>(f.layouts, cpu);
  const std::string name = backend->name();
  Tracker tracker(f.geometry, f.camera, f.b0, f.frame, options, f.layouts, std::move(backend));
  for (auto _ : state) benchmark::DoNotOptimize(tracker.track(f.frame).state.data());
  state.SetLabel("variant " + std::to_string(options.variant) + ", 5 iterations per stage, " + name);
  state.SetItemsProcessed(state.iterations());
}

// The host's per-frame check of a stream trained at a turned head, until its
// re-anchoring (RegionLossOptions::reanchor_visibility).
void BM_RegionVisibility(benchmark::State& state) {
  Fixture& f = Fixture::get();
  State turned = f.b0;
  turned[kRy] = 23.0f;
  const RegionVisibilityMeter meter((*f.layouts)[SfiKind::kPose]);
  for (auto _ : state) benchmark::DoNotOptimize(meter(f.geometry, turned));
  state.SetLabel("SFI_1, 23 degrees of yaw");
}

// What splitting one backend call over the pool costs: waking the other
// workers and waiting for them, around chunks that do nothing (wall time).
void BM_ThreadPoolRun(benchmark::State& state) {
  ThreadPool pool(static_cast<int>(state.range(0)));
  for (auto _ : state) pool.run(64, [](int, std::size_t, std::size_t) {});
  state.SetLabel(std::to_string(pool.workers()) + " workers, 64 empty items");
}

BENCHMARK(BM_PatchMaps)->DenseRange(0, 2);
BENCHMARK(BM_Warp)->DenseRange(0, 2);
BENCHMARK(BM_WarpResidual)->DenseRange(0, 2);
BENCHMARK(BM_WarpAvx2)->DenseRange(0, 2);
BENCHMARK(BM_ResidualTimesG)->Args({0, 6})->Args({1, 5})->Args({2, 4});
BENCHMARK(BM_SolveScalar)->Args({0, 6})->Args({1, 5})->Args({2, 4});
BENCHMARK(BM_SolveAvx2Fused)->Args({0, 6})->Args({1, 5})->Args({2, 4});
BENCHMARK(BM_TrackFrame)->ArgsProduct({{1, 2, 3}, {0, 1}})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RegionVisibility);
BENCHMARK(BM_ThreadPoolRun)->Arg(1)->Arg(2)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
