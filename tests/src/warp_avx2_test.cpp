// The AVX2 warp (sfi/warp_avx2.h) against the scalar reference of
// sfi/warp.h on awkward inputs: patch runs of every length around the 8-lane
// group size, patches partly outside the frame, samples exactly on the first
// and last row and column, invisible patches, NaN and infinite maps, frames
// with padded rows, 2×2 frames, and frames that end at an unreadable page
// (a gather that reads past the frame crashes the test). The contract: the
// same valid set and values within 1e-6 (grey levels in [0, 1]), for the warp
// and for the reference blend built on it. The fused
// warp + residual + r·G against Eigen's predict and a double-precision sum.
#include "cca/regression.h"
#include "sfi/warp.h"
#include "sfi/warp_avx2.h"
#include "sfi/sfi_sampler.h"
#include "test_data.h"
#include "matchers.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <sys/mman.h>
#include <unistd.h>

#include <cmath>
#include <limits>
#include <random>

namespace face {
namespace {

constexpr float kMaxAbsDifference = 1e-6f;

// Skips on CPUs without AVX2 (the scalar path is all they run).
#define REQUIRE_AVX2()                                                   \
  do {                                                                   \
    if (!avx2_warp_available()) GTEST_SKIP() << "no AVX2 + FMA on this CPU"; \
  } while (0)

// A layout by hand: patch runs of the given lengths over a 16-wide SFI
// raster (only begin, end, col and row matter to the warp).
SfiLayout layout_with_runs(const std::vector<int>& runs) {
  SfiLayout layout;
  layout.name = "test layout";
  for (int length : runs) {
    SfiPatch patch;
    patch.bary_from_sfi.setZero();  // unused by the warp
    patch.begin = layout.pixel_count();
    for (int k = 0; k < length; ++k) {
      const int i = layout.pixel_count();
      layout.col.push_back(static_cast<float>(i % 16));
      layout.row.push_back(static_cast<float>(i / 16));
      layout.patch_of_pixel.push_back(static_cast<int>(layout.patches.size()));
    }
    patch.end = layout.pixel_count();
    layout.patches.push_back(patch);
  }
  layout.width = 16;
  layout.height = layout.pixel_count() / 16 + 1;
  return layout;
}

// (u, v) = A·(col, row, 1) for every patch, from one map.
PatchMaps same_map(const SfiLayout& layout, std::array<float, 8> a) {
  PatchMaps maps;
  for (size_t p = 0; p < layout.patches.size(); ++p) maps.table.insert(maps.table.end(), a.begin(), a.end());
  return maps;
}

// Random maps that scatter patches over and around a w×h frame; every
// seventh patch invisible.
PatchMaps random_maps(const SfiLayout& layout, int w, int h, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> scale(-1.5f, 1.5f), shift(-0.3f, 1.3f);
  PatchMaps maps;
  for (size_t p = 0; p < layout.patches.size(); ++p) {
    const float visible = p % 7 == 3 ? 0.0f : 1.0f;
    const std::array<float, 8> a{scale(rng), scale(rng), shift(rng) * static_cast<float>(w), visible,
                                 scale(rng), scale(rng), shift(rng) * static_cast<float>(h), 0.0f};
    maps.table.insert(maps.table.end(), a.begin(), a.end());
  }
  return maps;
}

cv::Mat noise(int w, int h, std::uint32_t seed) {
  cv::Mat m(h, w, CV_8UC1);
  cv::RNG rng(seed);
  rng.fill(m, cv::RNG::UNIFORM, 0, 256);
  return m;
}

struct Warped {
  std::vector<float> x;
  std::vector<std::uint8_t> valid;
  int count = 0;
};

Warped scalar_warp(const SfiLayout& layout, const PatchMaps& maps, const GreyView& frame) {
  Warped w{std::vector<float>(layout.pixel_count(), -1.0f), std::vector<std::uint8_t>(layout.pixel_count(), 7)};
  w.count = warp_sfi(layout, maps, frame, w.x, w.valid);
  return w;
}

Warped avx2_warp(const SfiLayout& layout, const PatchMaps& maps, const GreyView& frame) {
  Warped w{std::vector<float>(layout.pixel_count(), -2.0f), std::vector<std::uint8_t>(layout.pixel_count(), 9)};
  w.count = warp_sfi_avx2(layout, maps, frame, w.x, w.valid);
  return w;
}

constexpr float kAlpha = 0.85f;

std::vector<float> scalar_blend(const Warped& w, std::vector<float> x_ref) {
  for (std::size_t i = 0; i < x_ref.size(); ++i)
    if (w.valid[i]) x_ref[i] = kAlpha * x_ref[i] + (1.0f - kAlpha) * w.x[i];
  return x_ref;
}

std::vector<float> some_reference(int n) {
  std::vector<float> x_ref(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) x_ref[i] = 0.3f + 0.001f * static_cast<float>(i % 101);
  return x_ref;
}

// The contract for every kernel built on the AVX2 warp, with what reproduces
// a failure: the warp itself and the reference blend.
void expect_same_warp(const SfiLayout& layout, const PatchMaps& maps, const GreyView& frame, const std::string& what) {
  const Warped ref = scalar_warp(layout, maps, frame), simd = avx2_warp(layout, maps, frame);
  EXPECT_EQ(simd.count, ref.count) << what;
  EXPECT_THAT(simd.valid, ::testing::ContainerEq(ref.valid)) << what;
  EXPECT_THAT(simd.x, testing::MaxAbsDiffWithin(ref.x, kMaxAbsDifference)) << what;

  const std::vector<float> x_ref = some_reference(layout.pixel_count());

  std::vector<float> blended = x_ref;
  EXPECT_EQ(warp_blend_reference_avx2(layout, maps, frame, kAlpha, blended), ref.count) << what;
  const std::vector<float> expected_blend = scalar_blend(ref, x_ref);
  float max_blend = 0;
  for (std::size_t i = 0; i < x_ref.size(); ++i) max_blend = std::max(max_blend, std::abs(blended[i] - expected_blend[i]));
  EXPECT_LE(max_blend, kMaxAbsDifference) << what << " (reference blend)";
}

GreyView view_of(const cv::Mat& m) { return {m.data, m.cols, m.rows, static_cast<std::ptrdiff_t>(m.step)}; }

TEST(WarpAvx2, PatchRunsOfEveryLengthAroundTheGroupSize) {
  REQUIRE_AVX2();
  const SfiLayout layout = layout_with_runs({0, 1, 7, 8, 9, 0, 3, 16, 17, 5, 2, 31, 1, 1, 1, 12, 0, 5});
  ASSERT_NE(layout.pixel_count() % 8, 0) << "the last group should be partial";
  const cv::Mat frame = noise(41, 29, 1);
  for (std::uint32_t seed = 0; seed < 200; ++seed)
    expect_same_warp(layout, random_maps(layout, 41, 29, seed), view_of(frame), "seed " + std::to_string(seed));
}

TEST(WarpAvx2, PaperLayoutsAtRandomMapsOverAPaddedFrame) {
  REQUIRE_AVX2();
  const auto layouts = SfiLayouts::build(testing::candide());
  // A 97×61 window of a wider image: rows 131 bytes apart.
  const cv::Mat wide = noise(131, 70, 2);
  const cv::Mat frame = wide(cv::Rect(17, 5, 97, 61));
  ASSERT_EQ(frame.step, 131u);
  for (const SfiLayout& layout : layouts->layout)
    for (std::uint32_t seed = 0; seed < 20; ++seed)
      expect_same_warp(layout, random_maps(layout, 97, 61, seed), view_of(frame), layout.name + " seed " + std::to_string(seed));
}

TEST(WarpAvx2, SamplesOnTheFrameEdgesAndJustOutside) {
  REQUIRE_AVX2();
  const SfiLayout layout = layout_with_runs({13, 8, 27});
  const int w = 23, h = 11;
  const cv::Mat frame = noise(w, h, 3);
  const float last_u = static_cast<float>(w - 1), last_v = static_cast<float>(h - 1);
  const float above = std::numeric_limits<float>::infinity();
  // Each map pins u or v to an edge (or just beyond it) and lets the other run with the pixel index.
  const std::vector<std::pair<std::string, std::array<float, 8>>> cases = {
      {"last column", {0, 0, last_u, 1, 0.1f, 0.2f, 0, 0}},
      {"first column", {0, 0, 0, 1, 0.1f, 0.2f, 0, 0}},
      {"last row", {0.3f, 0.1f, 0, 1, 0, 0, last_v, 0}},
      {"first row", {0.3f, 0.1f, 0, 1, 0, 0, 0, 0}},
      {"bottom-right corner", {0, 0, last_u, 1, 0, 0, last_v, 0}},
      {"just right of the frame", {0, 0, std::nextafter(last_u, above), 1, 0.1f, 0.2f, 0, 0}},
      {"just below the frame", {0.3f, 0.1f, 0, 1, 0, 0, std::nextafter(last_v, above), 0}},
      {"just left of the frame", {0, 0, -std::numeric_limits<float>::denorm_min(), 1, 0.1f, 0.2f, 0, 0}},
      {"across the right edge", {1.0f, 0, last_u - 6.5f, 1, 0, 0.5f, 0, 0}},
      {"across the bottom edge", {0.5f, 0, 0, 1, 0, 1.0f, last_v - 1.0f, 0}},
  };
  for (const auto& [what, a] : cases) expect_same_warp(layout, same_map(layout, a), view_of(frame), what);
}

TEST(WarpAvx2, InvisibleAndNonFiniteMapsGiveNoSamples) {
  REQUIRE_AVX2();
  const SfiLayout layout = layout_with_runs({5, 11, 8, 4});
  const cv::Mat frame = noise(30, 30, 4);
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  const std::vector<std::pair<std::string, std::array<float, 8>>> cases = {
      {"invisible", {0.5f, 0, 3, 0, 0, 0.5f, 3, 0}},
      {"NaN u", {nan, 0, 3, 1, 0, 0.5f, 3, 0}},
      {"NaN v offset", {0.5f, 0, 3, 1, 0, 0.5f, nan, 0}},
      {"infinite u", {0, 0, inf, 1, 0, 0.5f, 3, 0}},
      {"minus infinite v", {0.5f, 0, 3, 1, 0, 0, -inf, 0}},
      {"NaN visible flag (counts as visible, as in the scalar warp)", {0.5f, 0, 3, nan, 0, 0.5f, 3, 0}},
  };
  for (const auto& [what, a] : cases) expect_same_warp(layout, same_map(layout, a), view_of(frame), what);
  // Independently of the scalar warp: invisible and NaN maps sample nothing.
  EXPECT_EQ(avx2_warp(layout, same_map(layout, cases[0].second), view_of(frame)).count, 0);
  const Warped with_nan = avx2_warp(layout, same_map(layout, cases[1].second), view_of(frame));
  EXPECT_EQ(with_nan.count, 0);
  for (float value : with_nan.x) EXPECT_EQ(value, 0.0f);
}

TEST(WarpAvx2, TinyFrames) {
  REQUIRE_AVX2();
  const SfiLayout layout = layout_with_runs({9, 3, 20});
  for (const auto& [w, h] : std::vector<std::pair<int, int>>{{2, 2}, {2, 7}, {7, 2}, {3, 3}}) {
    const cv::Mat frame = noise(w, h, static_cast<std::uint32_t>(10 * w + h));
    for (std::uint32_t seed = 0; seed < 50; ++seed)
      expect_same_warp(layout, random_maps(layout, w, h, seed), view_of(frame),
                       std::to_string(w) + "×" + std::to_string(h) + " seed " + std::to_string(seed));
  }
}

TEST(WarpAvx2, KnownValuesOnARamp) {
  REQUIRE_AVX2();
  // grey = 10·u + v on a 20×12 frame: bilinear sampling reproduces it exactly.
  cv::Mat frame(12, 20, CV_8UC1);
  for (int v = 0; v < 12; ++v)
    for (int u = 0; u < 20; ++u) frame.at<std::uint8_t>(v, u) = static_cast<std::uint8_t>(10 * u + v);
  const SfiLayout layout = layout_with_runs({19});
  // u = col + 0.25 on the last row (v = 11): the clamped base with its far weight 1.
  const PatchMaps maps = same_map(layout, {1.0f, 0, 0.25f, 1, 0, 0, 11.0f, 0});
  const Warped w = avx2_warp(layout, maps, view_of(frame));
  EXPECT_EQ(w.count, 19);
  for (int i = 0; i < 19; ++i) {
    const float u = layout.col[i] + 0.25f;
    EXPECT_NEAR(w.x[i], (10.0f * u + 11.0f) / 255.0f, 1e-6f) << "pixel " << i;
  }
}

// A w×h frame whose last byte (at_end) or first byte (!at_end) touches a
// page that may not be read, so that a gather outside the frame crashes.
class GuardedFrame {
 public:
  GuardedFrame(int w, int h, bool at_end) {
    page_ = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
    const std::size_t bytes = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
    const std::size_t data_pages = (bytes + page_ - 1) / page_;
    size_ = (data_pages + 2) * page_;
    void* mem = mmap(nullptr, size_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (mem == MAP_FAILED) throw std::runtime_error("mmap failed");
    base_ = static_cast<std::uint8_t*>(mem);
    mprotect(base_, page_, PROT_NONE);
    mprotect(base_ + (data_pages + 1) * page_, page_, PROT_NONE);
    std::uint8_t* data = at_end ? base_ + (data_pages + 1) * page_ - bytes : base_ + page_;
    for (std::size_t i = 0; i < bytes; ++i) data[i] = static_cast<std::uint8_t>(i * 37 + 11);
    view_ = {data, w, h, w};
  }
  ~GuardedFrame() { munmap(base_, size_); }
  GuardedFrame(const GuardedFrame&) = delete;
  GuardedFrame& operator=(const GuardedFrame&) = delete;
  const GreyView& view() const { return view_; }

 private:
  std::size_t page_ = 0, size_ = 0;
  std::uint8_t* base_ = nullptr;
  GreyView view_;
};

TEST(WarpAvx2, NeverReadsOutsideTheFrame) {
  REQUIRE_AVX2();
  const SfiLayout layout = layout_with_runs({8, 8, 8, 5});
  for (bool at_end : {true, false}) {
    const GuardedFrame frame(13, 6, at_end);
    const float last_u = 12.0f, last_v = 5.0f;
    for (const std::array<float, 8>& a : std::vector<std::array<float, 8>>{
             {0, 0, last_u, 1, 0, 0, last_v, 0},          // the last pixel
             {0.4f, 0, last_u - 11.6f, 1, 0, 0, last_v, 0},  // along the last row
             {0, 0, last_u, 1, 0, 0.2f, 0, 0},             // down the last column
             {0, 0, 0, 1, 0, 0, 0, 0}}) {                  // the first pixel
      expect_same_warp(layout, same_map(layout, a), frame.view(), at_end ? "frame at a page end" : "frame at a page start");
    }
    for (std::uint32_t seed = 0; seed < 50; ++seed)
      expect_same_warp(layout, random_maps(layout, 13, 6, seed), frame.view(), "guarded, seed " + std::to_string(seed));
  }
}

TEST(WarpAvx2, RejectsWhatTheScalarWarpRejects) {
  REQUIRE_AVX2();
  const SfiLayout layout = layout_with_runs({5, 6});
  const cv::Mat frame = noise(10, 10, 5);
  const PatchMaps maps = same_map(layout, {1, 0, 0, 1, 0, 1, 0, 0});
  std::vector<float> x(11), short_x(10);
  std::vector<std::uint8_t> valid(11);
  EXPECT_THROW(warp_sfi_avx2(layout, maps, view_of(frame), short_x, valid), std::invalid_argument);
  EXPECT_THROW(warp_sfi_avx2(layout, maps, {frame.data, 1, 10, 10}, x, valid), std::invalid_argument);
  PatchMaps too_few = maps;
  too_few.table.resize(kPatchMapFloats);
  EXPECT_THROW(warp_sfi_avx2(layout, too_few, view_of(frame), x, valid), std::invalid_argument);
}

// ---- fused warp + residual + r·G ----

struct FusedCase {
  SfiLayout layout;
  PatchMaps maps;
  cv::Mat frame;
  std::vector<float> x_ref;
  cca::RegressionModel model;
};

FusedCase fused_case(const SfiLayout& layout, int p, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  FusedCase c{layout, random_maps(layout, 53, 47, seed), noise(53, 47, seed + 100), {}, {}};
  for (int i = 0; i < layout.pixel_count(); ++i) c.x_ref.push_back(0.5f + 0.2f * normal(rng));
  c.model.G = Eigen::MatrixXf::NullaryExpr(layout.pixel_count(), p, [&] { return 0.05f * normal(rng); });
  c.model.input_mean = Eigen::RowVectorXf::NullaryExpr(layout.pixel_count(), [&] { return 0.01f * normal(rng); });
  c.model.output_mean = Eigen::RowVectorXf::NullaryExpr(p, [&] { return 0.1f * normal(rng); });
  return c;
}

// The fused r·G + bias against Eigen's predict on the scalar residual, both
// measured against the product in double: within 1e-5 of the sum of the
// terms' magnitudes (float rounding of ~5000-term sums in any order).
void expect_fused_matches_predict(const FusedCase& c, const std::string& what) {
  const int n = c.layout.pixel_count(), p = static_cast<int>(c.model.G.cols());
  std::vector<float> x(n), r(n);
  const int valid = warp_residual(c.layout, c.maps, view_of(c.frame), c.x_ref, x, r);
  const Eigen::Map<const Eigen::RowVectorXf> residual(r.data(), n);
  const Eigen::RowVectorXf eigen = c.model.predict(residual);

  std::vector<float> fused(static_cast<std::size_t>(p));
  EXPECT_EQ(warp_residual_times_g_avx2(c.layout, c.maps, view_of(c.frame), c.x_ref, c.model.G, fused), valid) << what;
  const Eigen::RowVectorXf bias = c.model.bias();

  const Eigen::RowVectorXd centred = (residual - c.model.input_mean).cast<double>();
  const Eigen::RowVectorXd exact = centred * c.model.G.cast<double>() + c.model.output_mean.cast<double>();
  const Eigen::RowVectorXd magnitude = centred.cwiseAbs() * c.model.G.cast<double>().cwiseAbs() +
                                       c.model.output_mean.cast<double>().cwiseAbs();
  for (int k = 0; k < p; ++k) {
    const double bound = 1e-5 * magnitude[k];
    EXPECT_NEAR(static_cast<double>(fused[static_cast<std::size_t>(k)] + bias[k]), exact[k], bound) << what << ", column " << k;
    EXPECT_NEAR(static_cast<double>(eigen[k]), exact[k], bound) << what << ", column " << k << " (Eigen)";
  }
}

TEST(WarpAvx2Fused, MatchesEigensPredictForEveryColumnCount) {
  REQUIRE_AVX2();
  const SfiLayout layout = layout_with_runs({3, 8, 17, 0, 40, 9, 1, 25, 60, 7});
  for (int p = 1; p <= kMaxFusedParams; ++p)
    expect_fused_matches_predict(fused_case(layout, p, static_cast<std::uint32_t>(p)), "p = " + std::to_string(p));
}

TEST(WarpAvx2Fused, MatchesEigensPredictOnThePaperLayouts) {
  REQUIRE_AVX2();
  const auto layouts = SfiLayouts::build(testing::candide());
  const std::array<int, kSfiKindCount> p{6, 5, 4};
  for (int k = 0; k < kSfiKindCount; ++k)
    for (std::uint32_t seed = 0; seed < 5; ++seed)
      expect_fused_matches_predict(fused_case(layouts->layout[k], p[k], seed), layouts->layout[k].name + " seed " + std::to_string(seed));
}

TEST(WarpAvx2Fused, AllInvalidGivesZero) {
  REQUIRE_AVX2();
  FusedCase c = fused_case(layout_with_runs({10, 20}), 6, 7);
  c.maps = same_map(c.layout, {1, 0, 1e6f, 1, 0, 1, 0, 0});  // far right of the frame
  std::vector<float> fused(6, 1.0f);
  EXPECT_EQ(warp_residual_times_g_avx2(c.layout, c.maps, view_of(c.frame), c.x_ref, c.model.G, fused), 0);
  for (float value : fused) EXPECT_EQ(value, 0.0f);
}

TEST(WarpAvx2Fused, RejectsBadShapes) {
  REQUIRE_AVX2();
  const FusedCase c = fused_case(layout_with_runs({10, 20}), 6, 8);
  std::vector<float> five(5), seventeen(17), six(6);
  EXPECT_THROW(warp_residual_times_g_avx2(c.layout, c.maps, view_of(c.frame), c.x_ref, c.model.G, five),
               std::invalid_argument);
  const Eigen::MatrixXf too_wide = Eigen::MatrixXf::Zero(30, 17);
  EXPECT_THROW(warp_residual_times_g_avx2(c.layout, c.maps, view_of(c.frame), c.x_ref, too_wide, seventeen),
               std::invalid_argument);
  const Eigen::MatrixXf too_short = Eigen::MatrixXf::Zero(29, 6);
  EXPECT_THROW(warp_residual_times_g_avx2(c.layout, c.maps, view_of(c.frame), c.x_ref, too_short, six),
               std::invalid_argument);
}

}  // namespace
}  // namespace face
