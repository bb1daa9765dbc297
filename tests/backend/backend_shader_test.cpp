// Every shader against its CPU reference (the CPU backend and sfi/warp.h):
// the warp with its masks, Δb of every stage, the residual statistics and
// the reference update, for every variant, 1 and 7 streams, frames of
// awkward and different sizes, faces turned and partly outside the frame,
// and several workgroup sizes, block counts and frame layouts.
#include "backend/cpu_backend.h"
#include "backend_test_fixture.h"
#include "face_scene.h"
#include "synthetic_face.h"
#include "train/stages.h"
#include "matchers.h"
#include "region_stats_match.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace face::testing {
namespace {

// Bounds, all in the SFI's grey units (0..1) or Δb's units.
constexpr double kSampleAbs = 1e-6;        // warp samples and residuals: the same float operations as the CPU
constexpr double kReferenceAbs = 1e-6;     // x_ref after the update
constexpr double kDeltaAbs = 1e-5;         // Δb, absolute
constexpr double kDeltaRel = 2e-6;         // Δb, relative to Σ|r_i − r̄_i||G_ij| + |Δb̄_j| (the sum's own scale)
constexpr double kStatsRel = 2e-6;         // residual statistics, relative

struct ShaderCase {
  int variant;
  int streams;
  std::uint32_t blocks;          // 0: the backend's choice
  std::uint32_t workgroup_size;  // 0: the backend's choice
  FrameLayout frame_layout;
};

std::string describe(const ShaderCase& c) {
  std::ostringstream s;
  s << "variant " << c.variant << ", " << c.streams << " streams, blocks " << c.blocks << ", workgroup "
    << c.workgroup_size << ", frames as " << frame_layout_name(c.frame_layout);
  return s.str();
}

// Stream s's face: turned, moved partly out of the frame, nearer or farther.
State pose_of(int s, const State& rest) {
  State b = rest;
  switch (s % 7) {
    case 0: b[kRy] = 4.0f; b[kTx] += 0.05f; break;
    case 1: b[kRy] = 38.0f; b[kRx] = -8.0f; break;                        // one side faces away
    case 2: b[kTx] -= 2.4f; b[kRz] = 12.0f; break;                        // out on the left
    case 3: b[kTx] += 1.1f; b[kTy] -= 0.5f; b[kRy] = -20.0f; break;       // out on the right and bottom
    case 4: b[kTz] *= 1.6f; b[kJawDrop] = 0.5f; break;                    // small
    case 5: b[kTz] *= 0.6f; b[kTy] += 0.35f; b[kEyesClosed] = 0.6f; break;  // large, out at the top
    case 6: b[kRx] = 28.0f; b[kRy] = -30.0f; break;                       // turned down and aside
  }
  return b;
}

class ShaderTest : public VulkanBackendTest, public ::testing::WithParamInterface<ShaderCase> {
 protected:
  void SetUp() override {
    VulkanBackendTest::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    const ShaderCase& c = GetParam();
    face_ = synthetic_face(c.variant, *layouts_, scenes_[0].geometry(), scenes_[0].camera(),
                           scenes_[0].rest(110.0f), scenes_[0].grey_at(scenes_[0].rest(110.0f)), 7 + c.variant);
    VulkanBackendOptions o = options();
    o.blocks_per_stream = c.blocks;
    o.workgroup_size = c.workgroup_size;
    o.frame_layout = c.frame_layout;
    vulkan_ = make_backend(layouts_, o);
    for (int s = 0; s < c.streams; ++s) {
      FaceScene& scene = scenes_[s % 2];  // two frame sizes
      states_.push_back(pose_of(s, scene.rest(s % 2 ? 80.0f : 110.0f)));
      State seen = states_.back();  // the frame shows the face a little off the state tracked
      seen[kRy] += 2.0f;
      seen[kTx] += 0.02f;
      frames_.push_back(scene.grey_at(seen));
      streams_.push_back(cpu_.add_stream(face_));
      ASSERT_EQ(vulkan_->add_stream(face_), streams_.back());
      cpu_.set_frame(s, frames_.back());
      vulkan_->set_frame(s, frames_.back());
    }
  }

  // Patch maps of `sfi` for every stream at its state.
  const std::vector<const PatchMaps*>& maps(SfiKind sfi) {
    maps_.resize(states_.size());
    pointers_.clear();
    for (std::size_t s = 0; s < states_.size(); ++s) {
      const FaceScene& scene = scenes_[s % 2];
      patch_maps_at(scene.geometry(), scene.camera(), states_[s], (*layouts_)[sfi], maps_[s]);
      pointers_.push_back(&maps_[s]);
    }
    return pointers_;
  }

  std::vector<SfiKind> used_sfis() const {
    std::vector<SfiKind> out;
    for (const LinearStage& st : face_.stages)
      if (std::find(out.begin(), out.end(), st.sfi) == out.end()) out.push_back(st.sfi);
    return out;
  }

  std::string repro(const std::string& what, int stream) const {
    return what + " of stream " + std::to_string(stream) + " (" + describe(GetParam()) + ")";
  }

  std::shared_ptr<const SfiLayouts> layouts_ = test_layouts();
  FaceScene scenes_[2] = {FaceScene({357, 283}, 11), FaceScene({211, 157}, 12)};
  TrainedFace face_;
  CpuBackend cpu_{layouts_};
  std::unique_ptr<VulkanBackend> vulkan_;
  std::vector<State> states_;
  std::vector<cv::Mat> frames_;
  std::vector<int> streams_;
  std::vector<PatchMaps> maps_;
  std::vector<const PatchMaps*> pointers_;
};

TEST_P(ShaderTest, WarpSamplesAndMasksMatchTheCpu) {
  int partial = 0, invalid_total = 0;
  for (SfiKind sfi : used_sfis()) {
    const SfiLayout& layout = (*layouts_)[sfi];
    const auto got = vulkan_->warp(sfi, streams_, maps(sfi));
    ASSERT_EQ(got.size(), streams_.size());
    for (std::size_t s = 0; s < streams_.size(); ++s) {
      std::vector<float> x(layout.pixel_count()), r(layout.pixel_count());
      std::vector<std::uint8_t> valid(layout.pixel_count());
      const int valid_count = warp_sfi(layout, maps_[s], grey_view(frames_[s]), x, valid);
      warp_residual(layout, maps_[s], grey_view(frames_[s]), face_.reference[static_cast<int>(sfi)], x, r);
      int mask_differences = 0;
      double x_err = 0, r_err = 0;
      for (int i = 0; i < layout.pixel_count(); ++i) {
        mask_differences += got[s].valid[i] != valid[i];
        x_err = std::max(x_err, std::abs(double(got[s].x[i]) - x[i]));
        r_err = std::max(r_err, std::abs(double(got[s].r[i]) - r[i]));
      }
      EXPECT_EQ(mask_differences, 0) << repro(layout.name + " mask", int(s));
      EXPECT_EQ(got[s].valid_count, valid_count) << repro(layout.name + " valid count", int(s));
      EXPECT_LE(x_err, kSampleAbs) << repro(layout.name + " samples", int(s));
      EXPECT_LE(r_err, kSampleAbs) << repro(layout.name + " residuals", int(s));
      std::printf("warp %s stream %zu: %d/%d valid, max |Δx| %.3g, max |Δr| %.3g\n", layout.name.c_str(), s,
                  valid_count, layout.pixel_count(), x_err, r_err);
      partial += valid_count > 0 && valid_count < layout.pixel_count();
      invalid_total += layout.pixel_count() - valid_count;
    }
  }
  if (GetParam().streams > 1) {
    EXPECT_GT(partial, 0) << "some faces must be partly hidden or outside";
    EXPECT_GT(invalid_total, 0);
  }
}

// Both regressions of every stage: G and the refinement's, which the model
// rows hold after G's (face_interface.h).
TEST_P(ShaderTest, DeltasOfEveryStageMatchTheCpu) {
  for (std::size_t k = 0; k < face_.stages.size(); ++k)
    for (bool refine : {false, true}) {
    const LinearStage& stage = face_.stages[k];
    ASSERT_TRUE(stage.has_refinement());
    const cca::RegressionModel& model = stage.model(refine);
    const StageModel which(static_cast<int>(k), refine);
    const std::string what = std::string(refine ? "refinement Δb" : "Δb") + " of stage " + std::to_string(k);
    const SfiLayout& layout = (*layouts_)[stage.sfi];
    const auto& m = maps(stage.sfi);
    std::vector<Eigen::VectorXf> want(streams_.size()), got(streams_.size());
    cpu_.solve(which, streams_, m, want);
    vulkan_->solve(which, streams_, m, got);
    for (std::size_t s = 0; s < streams_.size(); ++s) {
      ASSERT_EQ(got[s].size(), want[s].size()) << repro("Δb size", int(s));
      std::vector<float> x(layout.pixel_count()), r(layout.pixel_count());
      warp_residual(layout, *m[s], grey_view(frames_[s]), face_.reference[static_cast<int>(stage.sfi)], x, r);
      const Eigen::Map<const Eigen::RowVectorXf> rv(r.data(), layout.pixel_count());
      // The CPU forms (r − r̄)·G + Δb̄: its rounding scales with Σ|r_i − r̄_i||G_ij| + |Δb̄_j|.
      const Eigen::RowVectorXf scale =
          (rv - model.input_mean).cwiseAbs() * model.G.cwiseAbs() + model.output_mean.cwiseAbs();
      double max_abs = 0, max_rel = 0;
      for (Eigen::Index j = 0; j < want[s].size(); ++j) {
        const double e = std::abs(double(got[s][j]) - want[s][j]);
        max_abs = std::max(max_abs, e);
        max_rel = std::max(max_rel, e / std::max<double>(scale[j], 1e-30));
      }
      EXPECT_LE(max_abs, kDeltaAbs) << repro(what, int(s));
      EXPECT_LE(max_rel, kDeltaRel) << repro(what, int(s));
      std::printf("solve %s stream %zu: max |Δ| %.3g, max rel %.3g (|Δb| up to %.3g)\n", what.c_str(), s, max_abs,
                  max_rel, double(want[s].cwiseAbs().maxCoeff()));
    }
  }
}

TEST_P(ShaderTest, ResidualStatisticsMatchTheCpu) {
  for (SfiKind sfi : used_sfis()) {
    const auto& m = maps(sfi);
    std::vector<ResidualStats> want(streams_.size()), got(streams_.size());
    cpu_.residual_stats(sfi, streams_, m, want);
    vulkan_->residual_stats(sfi, streams_, m, got);
    int judged = 0;
    for (std::size_t s = 0; s < streams_.size(); ++s) {
      EXPECT_EQ(got[s].valid, want[s].valid) << repro("valid count", int(s));
      const auto rel = [](double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-12); };
      const double worst = std::max({rel(got[s].residual_sq, want[s].residual_sq),
                                     rel(got[s].reference_sum, want[s].reference_sum),
                                     rel(got[s].reference_sq, want[s].reference_sq)});
      EXPECT_LE(worst, kStatsRel) << repro("statistics", int(s));
      // Float sums over blocks on the device: the correlation, a ratio of their differences (which
      // cancel most in the small cells of SFI_2: 1.2e-4 measured), within 3e-4.
      judged += testing::expect_regions_match(got[s], want[s], 0, 1e-5, 3e-4, repro("region statistics", int(s)));
      std::printf("stats %s stream %zu: valid %d, max rel %.3g\n", (*layouts_)[sfi].name.c_str(), s, want[s].valid,
                  worst);
    }
    EXPECT_GE(2 * judged, kSfiRegions * static_cast<int>(streams_.size()))
        << (*layouts_)[sfi].name << ": most regions of most streams have a correlation to compare";
  }
}

TEST_P(ShaderTest, ReferenceUpdatesMatchTheCpu) {
  std::vector<int> every_other;
  for (int s : streams_)
    if (s % 2 == 0) every_other.push_back(s);
  for (int round = 0; round < 2; ++round) {
    for (SfiKind sfi : used_sfis()) {
      maps(sfi);
      std::vector<const PatchMaps*> chosen;
      for (int s : every_other) chosen.push_back(&maps_[s]);
      const float alpha = round == 0 ? 0.75f : 0.99f;
      cpu_.update_reference(sfi, every_other, chosen, alpha);
      vulkan_->update_reference(sfi, every_other, chosen, alpha);
    }
  }
  for (SfiKind sfi : used_sfis()) {
    for (int s : streams_) {
      const std::vector<float> want = cpu_.reference(s, sfi), got = vulkan_->reference(s, sfi);
      ASSERT_EQ(got.size(), want.size());
      double err = 0;
      for (std::size_t i = 0; i < want.size(); ++i) err = std::max(err, std::abs(double(got[i]) - want[i]));
      EXPECT_LE(err, kReferenceAbs) << repro((*layouts_)[sfi].name + " x_ref", s);
      if (s % 2) {
        EXPECT_EQ(got, face_.reference[static_cast<int>(sfi)]) << repro("untouched x_ref", s);
      }
      std::printf("update %s stream %d: max |Δx_ref| %.3g\n", (*layouts_)[sfi].name.c_str(), s, err);
    }
  }
  // Δb now uses the updated references on both sides.
  std::vector<Eigen::VectorXf> want(streams_.size()), got(streams_.size());
  const auto& m = maps(face_.stages[0].sfi);
  cpu_.solve(0, streams_, m, want);
  vulkan_->solve(0, streams_, m, got);
  for (std::size_t s = 0; s < streams_.size(); ++s)
    EXPECT_THAT(got[s], testing::MaxAbsDiffWithin(want[s], kDeltaAbs)) << repro("Δb after the update", int(s));
}

INSTANTIATE_TEST_SUITE_P(
    Variants, ShaderTest,
    ::testing::Values(ShaderCase{1, 1, 0, 0, FrameLayout::kAuto}, ShaderCase{2, 7, 0, 0, FrameLayout::kAuto},
                      ShaderCase{3, 7, 0, 0, FrameLayout::kAuto}, ShaderCase{3, 1, 0, 0, FrameLayout::kAuto},
                      ShaderCase{3, 7, 3, 32, FrameLayout::kBytes}, ShaderCase{1, 7, 5, 128, FrameLayout::kPairs},
                      ShaderCase{2, 1, 2, 64, FrameLayout::kBytes}, ShaderCase{3, 7, 1, 16, FrameLayout::kPairs}, ShaderCase{1, 7, 0, 8, FrameLayout::kBytes}, ShaderCase{2, 7, 2, 32, FrameLayout::kQuads}),
    [](const ::testing::TestParamInfo<ShaderCase>& param) {
      const ShaderCase& c = param.param;
      return "v" + std::to_string(c.variant) + "_s" + std::to_string(c.streams) + "_b" + std::to_string(c.blocks) +
             "_wg" + std::to_string(c.workgroup_size) + "_" + frame_layout_name(c.frame_layout);
    });

}  // namespace
}  // namespace face::testing
