// The threaded and AVX2 CPU backend against the single-threaded scalar one
// on many streams: the same deltas, residual statistics and updated
// references (exactly, when only the thread count differs; within float
// rounding of r·G between AVX2 and scalar), errors on worker threads
// reaching the caller, and the options.
#include "backend/cpu_backend.h"
#include "scoped_env.h"
#include "sfi/warp_avx2.h"
#include "synthetic_face.h"
#include "test_data.h"
#include "train/stages.h"
#include "matchers.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <cstdlib>
#include <random>

namespace face {
namespace {

constexpr int kStreams = 64;
constexpr int kVariant = 3;

// 64 streams of the paper's variant 3 with random G, each on its own frame
// (some of them windows with padded rows) and at its own pose, some partly
// outside the frame.
struct Scene {
  std::shared_ptr<const SfiLayouts> layouts = SfiLayouts::build(testing::candide());
  FaceGeometry geometry{testing::candide(), {}};
  Camera camera = Camera::default_for(160, 120);
  std::vector<cv::Mat> frames;
  std::vector<State> states;
  std::vector<TrainedFace> faces;

  Scene() {
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> shift(-0.45f, 0.45f), turn(-25.0f, 25.0f);
    for (int s = 0; s < kStreams; ++s) {
      cv::Mat wide(130, 160 + 13 * (s % 3), CV_8UC1);
      cv::RNG(static_cast<std::uint64_t>(s + 1)).fill(wide, cv::RNG::UNIFORM, 0, 256);
      cv::GaussianBlur(wide, wide, {0, 0}, 1.5);
      frames.push_back(wide(cv::Rect(s % 3, 3, 160, 120)));
      State b = State::Zero();
      b[kTz] = 2.0f;
      b[kTx] = shift(rng);
      b[kTy] = shift(rng);
      b[kRy] = turn(rng);
      faces.push_back(testing::synthetic_face(kVariant, *layouts, geometry, camera, b, frames.back(),
                                              static_cast<std::uint32_t>(s)));
      // Tracked a little away from where it was trained.
      b[kTx] += 0.02f;
      b[kRz] += 3.0f;
      states.push_back(b);
    }
  }
  static const Scene& get() {
    static const Scene scene;
    return scene;
  }
};

struct Outcome {
  std::vector<std::vector<Eigen::VectorXf>> deltas;  // per solve call, per stream
  std::vector<ResidualStats> stats;
  std::vector<std::vector<float>> references;  // per stream and SFI
};

std::vector<const PatchMaps*> pointers(const std::vector<PatchMaps>& maps, const std::vector<int>& streams) {
  std::vector<const PatchMaps*> out;
  for (int s : streams) out.push_back(&maps[static_cast<std::size_t>(s)]);
  return out;
}

// Every call of the interface, twice over the stages (the second time on
// the updated references), as MultiTracker makes them.
Outcome run_calls(CpuBackend& backend) {
  const Scene& scene = Scene::get();
  for (int s = 0; s < kStreams; ++s) EXPECT_EQ(backend.add_stream(scene.faces[s]), s);
  for (int s = 0; s < kStreams; ++s) backend.set_frame(s, scene.frames[s]);
  std::vector<int> all(kStreams);
  for (int s = 0; s < kStreams; ++s) all[s] = s;
  // The trusted streams in a shuffled order: every third left out.
  std::vector<int> trusted;
  for (int s = kStreams - 1; s >= 0; --s)
    if (s % 3) trusted.push_back((s * 7) % kStreams);
  auto maps_of = [&](SfiKind sfi) {
    std::vector<PatchMaps> maps(kStreams);
    for (int s = 0; s < kStreams; ++s)
      patch_maps_at(scene.geometry, scene.camera, scene.states[s], (*scene.layouts)[sfi], maps[s]);
    return maps;
  };
  const std::vector<StageSpec> stages = variant_stages(kVariant);
  Outcome out;
  auto solve_all = [&] {
    for (int stage = 0; stage < static_cast<int>(stages.size()); ++stage) {
      const std::vector<PatchMaps> maps = maps_of(stages[stage].sfi);
      std::vector<Eigen::VectorXf> deltas(kStreams);
      backend.solve(stage, all, pointers(maps, all), deltas);
      out.deltas.push_back(std::move(deltas));
    }
  };
  solve_all();
  const std::vector<PatchMaps> pose = maps_of(SfiKind::kPose);
  out.stats.resize(kStreams);
  backend.residual_stats(SfiKind::kPose, all, pointers(pose, all), out.stats);
  for (const StageSpec& spec : stages) {
    const std::vector<PatchMaps> maps = maps_of(spec.sfi);
    backend.update_reference(spec.sfi, trusted, pointers(maps, trusted), 0.8f);
  }
  solve_all();
  for (int s = 0; s < kStreams; ++s)
    for (const StageSpec& spec : stages) out.references.push_back(backend.reference(s, spec.sfi));
  return out;
}

CpuBackendOptions options(int threads, CpuSimd simd) {
  CpuBackendOptions o;
  o.threads = threads;
  o.simd = simd;
  return o;
}

// delta_tolerance 0 and reference_tolerance 0: bit for bit.
void expect_same_outcome(const Outcome& a, const Outcome& b, float delta_tolerance, float reference_tolerance) {
  ASSERT_EQ(a.deltas.size(), b.deltas.size());
  for (std::size_t call = 0; call < a.deltas.size(); ++call)
    for (int s = 0; s < kStreams; ++s) {
      const Eigen::VectorXf& da = a.deltas[call][s];
      const Eigen::VectorXf& db = b.deltas[call][s];
      EXPECT_THAT(da, testing::MaxAbsDiffWithin(db, delta_tolerance)) << "solve " << call << ", stream " << s;
    }
  for (int s = 0; s < kStreams; ++s) {
    EXPECT_EQ(a.stats[s].valid, b.stats[s].valid) << "stream " << s;
    EXPECT_NEAR(a.stats[s].residual_sq, b.stats[s].residual_sq, 1e-9 * (1 + a.stats[s].residual_sq)) << "stream " << s;
    EXPECT_NEAR(a.stats[s].reference_sum, b.stats[s].reference_sum, 1e-9 * (1 + a.stats[s].reference_sum)) << "stream " << s;
    EXPECT_NEAR(a.stats[s].reference_sq, b.stats[s].reference_sq, 1e-9 * (1 + a.stats[s].reference_sq)) << "stream " << s;
  }
  ASSERT_EQ(a.references.size(), b.references.size());
  for (std::size_t k = 0; k < a.references.size(); ++k)
    EXPECT_THAT(a.references[k], testing::MaxAbsDiffWithin(b.references[k], reference_tolerance)) << "reference " << k;
}

const Outcome& scalar_reference() {
  static const Outcome out = [] {
    CpuBackend backend(Scene::get().layouts, options(1, CpuSimd::kOff));
    return run_calls(backend);
  }();
  return out;
}

TEST(CpuBackendThreads, TheSceneExercisesPartialAndEmptySamples) {
  // Independent of any backend comparison: some poses lose pixels off the frame.
  const Outcome& ref = scalar_reference();
  const int pose_pixels = Scene::get().layouts->layout[0].pixel_count();
  int partial = 0;
  for (const ResidualStats& st : ref.stats) partial += st.valid > 0 && st.valid < pose_pixels * 9 / 10;
  EXPECT_GT(partial, 0);
  EXPECT_LT(partial, kStreams);
}

TEST(CpuBackendThreads, ThreadedScalarEqualsSingleThreadedScalar) {
  CpuBackend backend(Scene::get().layouts, options(3, CpuSimd::kOff));
  EXPECT_EQ(backend.name(), "cpu (scalar, 3 threads)");
  expect_same_outcome(run_calls(backend), scalar_reference(), 0.0f, 0.0f);
}

TEST(CpuBackendThreads, ThreadedAvx2EqualsSingleThreadedAvx2) {
  if (!avx2_warp_available()) GTEST_SKIP() << "no AVX2 + FMA on this CPU";
  CpuBackend single(Scene::get().layouts, options(1, CpuSimd::kOn));
  CpuBackend threaded(Scene::get().layouts, options(2, CpuSimd::kOn));
  EXPECT_EQ(single.name(), "cpu (avx2, 1 thread)");
  EXPECT_EQ(threaded.name(), "cpu (avx2, 2 threads)");
  expect_same_outcome(run_calls(threaded), run_calls(single), 0.0f, 0.0f);
}

TEST(CpuBackendThreads, Avx2MatchesTheScalarReference) {
  if (!avx2_warp_available()) GTEST_SKIP() << "no AVX2 + FMA on this CPU";
  CpuBackend backend(Scene::get().layouts, options(2, CpuSimd::kOn));
  // Deltas are O(1) sums of ~5000 float terms; references are grey levels in [0, 1].
  expect_same_outcome(run_calls(backend), scalar_reference(), 1e-4f, 1e-6f);
}

TEST(CpuBackendThreads, AnErrorOnAWorkerReachesTheCaller) {
  const Scene& scene = Scene::get();
  CpuBackend backend(scene.layouts, options(2, CpuSimd::kAuto));
  for (int s = 0; s < kStreams; ++s) backend.add_stream(scene.faces[s]);
  for (int s = 0; s < kStreams; ++s) backend.set_frame(s, scene.frames[s]);
  std::vector<PatchMaps> maps(kStreams);
  std::vector<int> streams(kStreams);
  for (int s = 0; s < kStreams; ++s) {
    patch_maps_at(scene.geometry, scene.camera, scene.states[s], (*scene.layouts)[SfiKind::kPose], maps[s]);
    streams[s] = s;
  }
  std::vector<Eigen::VectorXf> deltas(kStreams);
  std::vector<int> with_bad = streams;
  with_bad[kStreams - 3] = kStreams + 5;  // late in the list: most likely on the pool thread
  EXPECT_THROW(backend.solve(0, with_bad, pointers(maps, streams), deltas), std::out_of_range);
  // A stage the variant does not have, found on every worker.
  EXPECT_THROW(backend.solve(7, streams, pointers(maps, streams), deltas), std::out_of_range);
  // The backend still works, and gives what the scalar reference gives.
  backend.solve(0, streams, pointers(maps, streams), deltas);
  for (int s = 0; s < kStreams; ++s)
    EXPECT_THAT(deltas[s], testing::MaxAbsDiffWithin(scalar_reference().deltas[0][s], 1e-4f)) << "stream " << s;
}

TEST(CpuBackendThreads, RejectsMismatchedBatchesAndRepeatedStreams) {
  const Scene& scene = Scene::get();
  CpuBackend backend(scene.layouts, options(2, CpuSimd::kAuto));
  for (int s = 0; s < 4; ++s) backend.add_stream(scene.faces[s]);
  for (int s = 0; s < 4; ++s) backend.set_frame(s, scene.frames[s]);
  std::vector<PatchMaps> maps(4);
  for (int s = 0; s < 4; ++s)
    patch_maps_at(scene.geometry, scene.camera, scene.states[s], (*scene.layouts)[SfiKind::kPose], maps[s]);
  const std::vector<int> streams{0, 1, 2, 3}, repeated{0, 2, 2, 3};
  std::vector<Eigen::VectorXf> three(3);
  EXPECT_THROW(backend.solve(0, streams, pointers(maps, streams), three), std::invalid_argument);
  const std::vector<float> before = backend.reference(2, SfiKind::kPose);
  EXPECT_THROW(backend.update_reference(SfiKind::kPose, repeated, pointers(maps, streams), 0.5f), std::invalid_argument);
  EXPECT_EQ(backend.reference(2, SfiKind::kPose), before) << "a rejected update changed a reference";
}

using testing::ScopedEnv;

TEST(CpuBackendOptions, ThreadsAndSimdResolve) {
  EXPECT_THROW(options(-1, CpuSimd::kAuto).Check(), std::invalid_argument);
  EXPECT_THROW(options(100000, CpuSimd::kAuto).Check(), std::invalid_argument);
  EXPECT_GE(options(0, CpuSimd::kAuto).resolved_threads(), 1);
  EXPECT_EQ(options(3, CpuSimd::kAuto).resolved_threads(), 3);
  EXPECT_FALSE(options(1, CpuSimd::kOff).resolved_simd());
  if (avx2_warp_available()) {
    EXPECT_TRUE(options(1, CpuSimd::kOn).resolved_simd());
  } else {
    EXPECT_THROW(options(1, CpuSimd::kOn).resolved_simd(), std::runtime_error);
  }
  EXPECT_EQ(parse_cpu_simd("on"), CpuSimd::kOn);
  EXPECT_EQ(cpu_simd_name(CpuSimd::kOff), "off");
  EXPECT_THROW(parse_cpu_simd("avx2"), std::invalid_argument);
}

TEST(CpuBackendOptions, TheEnvironmentDecidesOnlyForAuto) {
  {
    const ScopedEnv env("CCA_CPU_SIMD", "off");
    EXPECT_FALSE(options(1, CpuSimd::kAuto).resolved_simd());
    EXPECT_EQ(CpuBackend(Scene::get().layouts, options(1, CpuSimd::kAuto)).name(), "cpu (scalar, 1 thread)");
    if (avx2_warp_available()) {
      EXPECT_TRUE(options(1, CpuSimd::kOn).resolved_simd());
    }
  }
  {
    const ScopedEnv env("CCA_CPU_SIMD", "sometimes");
    EXPECT_THROW(options(1, CpuSimd::kAuto).resolved_simd(), std::invalid_argument);
    EXPECT_FALSE(options(1, CpuSimd::kOff).resolved_simd());
  }
  {
    const ScopedEnv env("CCA_CPU_SIMD", "auto");
    EXPECT_EQ(options(1, CpuSimd::kAuto).resolved_simd(), avx2_warp_available());
  }
}

}  // namespace
}  // namespace face
