// The lighting changes of cca-synth (synth/lighting.h) do what their options
// say: each lit frame against the same frame rendered without them, pixel by
// pixel over the face, with the expected factor worked out here from the
// options (not from Lighting).

#include "../src/test_data.h"
#include "synth/lighting.h"
#include "synth/sequence.h"

#include <gtest/gtest.h>

#include <functional>

#include <cmath>
#include <numbers>

namespace face::synth {
namespace {

SynthOptions plain(std::uint32_t seed, int frames) {
  SynthOptions o;
  o.out_dir = "unused";
  o.trajectory.frames = frames;
  o.trajectory.seed = seed;
  return o;
}

// The same sequence twice: as rendered, and with `light` changed.
struct LitPair {
  LitPair(SynthOptions o, const std::function<void(LightingOptions&)>& light) : clean(testing::candide(), o), lit(lighter(o, light)) {}
  static SyntheticSequence lighter(SynthOptions o, const std::function<void(LightingOptions&)>& light) {
    light(o.degradation.lighting);
    return SyntheticSequence(testing::candide(), o);
  }
  SyntheticSequence clean, lit;
};

struct Ratios {
  double mean_ratio = 0;       // mean lit grey over mean clean grey, on the face
  double left = 0, right = 0;  // the same on the face's outer sixths of its box
  double face_left = 0, face_right = 0;
};

double grey(const cv::Vec3b& p) { return (static_cast<double>(p[0]) + p[1] + p[2]) / 3.0; }

Ratios ratios(const SynthFrame& lit, const SynthFrame& clean) {
  float lo = clean.vertices_in_image[0].x(), hi = lo;
  for (const auto& v : clean.vertices_in_image) {
    lo = std::min(lo, v.x());
    hi = std::max(hi, v.x());
  }
  const double sixth = (hi - lo) / 6.0;
  double sum_lit = 0, sum_clean = 0, left_lit = 0, left_clean = 0, right_lit = 0, right_clean = 0;
  for (int y = 0; y < clean.bgr.rows; ++y)
    for (int x = 0; x < clean.bgr.cols; ++x) {
      if (!clean.face_mask.at<uchar>(y, x)) continue;
      const double a = grey(lit.bgr.at<cv::Vec3b>(y, x)), b = grey(clean.bgr.at<cv::Vec3b>(y, x));
      sum_lit += a;
      sum_clean += b;
      if (x < lo + sixth) left_lit += a, left_clean += b;
      if (x > hi - sixth) right_lit += a, right_clean += b;
    }
  return {sum_lit / sum_clean, left_lit / left_clean, right_lit / right_clean, lo, hi};
}

TEST(Lighting, FaceBrightnessFollowsTheGainSwing) {
  LitPair pair(plain(3, 200), [](LightingOptions& l) {
    l.gain_swing = 0.3f;
    l.gain_swing_period_s = 8.0f;
  });
  SyntheticSequence &clean = pair.clean, &lit = pair.lit;
  for (int f : {0, 12, 25, 50, 75, 100, 125, 150, 175, 199}) {
    const double expected = 1.0 + 0.3 * std::sin(2.0 * std::numbers::pi * (f / 25.0) / 8.0);
    const Ratios r = ratios(lit.frame(f), clean.frame(f));
    // 8-bit rounding and the few texels that saturate at +30%.
    EXPECT_NEAR(r.mean_ratio, expected, 0.01) << "frame " << f;
  }
  EXPECT_EQ(cv::norm(lit.frame(0).bgr, clean.frame(0).bgr, cv::NORM_INF), 0.0) << "frame 0 is lit as trained";
}

TEST(Lighting, SideLightBrightensOneSideOfTheFaceAndDarkensTheOther) {
  LitPair pair(plain(4, 200), [](LightingOptions& l) {
    l.side_light = 0.4f;
    l.side_light_period_s = 10.0f;
  });
  SyntheticSequence &clean = pair.clean, &lit = pair.lit;
  for (int f : {0, 31, 62, 125, 187}) {
    const double slope = 0.4 * std::sin(2.0 * std::numbers::pi * (f / 25.0) / 10.0);
    const Ratios r = ratios(lit.frame(f), clean.frame(f));
    // The outer sixths sit at |u| in [2/3, 1]: about ±5/6 of the slope.
    EXPECT_NEAR(r.right, 1.0 + slope * 5.0 / 6.0, 0.03) << "frame " << f;
    EXPECT_NEAR(r.left, 1.0 - slope * 5.0 / 6.0, 0.03) << "frame " << f;
    EXPECT_NEAR(r.mean_ratio, 1.0, 0.05) << "frame " << f << ": the face as a whole stays about as bright";
  }
  // At 2.5 s (a quarter period) the light is at one extreme: ±40% at the face's edges.
  const Ratios extreme = ratios(lit.frame(62), clean.frame(62));
  EXPECT_GT(extreme.right / extreme.left, 1.8);
}

TEST(Lighting, FlickerChangesTheGainEveryFrameWithinItsBound) {
  LitPair pair(plain(5, 60), [](LightingOptions& l) { l.flicker = 0.1f; });
  SyntheticSequence &clean = pair.clean, &lit = pair.lit;
  double sum = 0, sum_sq = 0, previous = 1.0;
  int changes = 0;
  const int frames = 40;
  for (int f = 0; f < frames; ++f) {
    const double g = ratios(lit.frame(f), clean.frame(f)).mean_ratio;
    if (f == 0) {
      EXPECT_NEAR(g, 1.0, 1e-9);
    }
    EXPECT_GT(g, 0.9 - 0.005) << "frame " << f;
    EXPECT_LT(g, 1.1 + 0.005) << "frame " << f;
    changes += std::abs(g - previous) > 0.005;
    previous = g;
    sum += g;
    sum_sq += g * g;
  }
  const double mean = sum / frames, sd = std::sqrt(sum_sq / frames - mean * mean);
  EXPECT_NEAR(mean, 1.0, 0.03);
  EXPECT_GT(sd, 0.1 / std::sqrt(3.0) * 0.6) << "uniform in ±10% has sd 0.058";
  EXPECT_GT(changes, frames * 3 / 4);
}

TEST(Lighting, ShadowDarkensOneSideOnceFadedInAndLeavesTheOther) {
  SynthOptions o = plain(6, 100);
  o.trajectory.max_shift = 0.0f;  // the face stays put under the shadow's edge
  o.trajectory.max_yaw_deg = 0.0f;
  LitPair pair(o, [](LightingOptions& l) {
    l.shadow_depth = 0.5f;
    l.shadow_fade_s = 2.0f;
  });
  SyntheticSequence &clean = pair.clean, &lit = pair.lit;
  EXPECT_EQ(cv::norm(lit.frame(0).bgr, clean.frame(0).bgr, cv::NORM_INF), 0.0) << "faded in from nothing";
  const Ratios half = ratios(lit.frame(25), clean.frame(25));
  EXPECT_NEAR(half.left, 1.0 - 0.25, 0.02) << "1 s into a 2 s fade: half the depth";
  for (int f : {60, 99}) {
    const Ratios r = ratios(lit.frame(f), clean.frame(f));
    EXPECT_NEAR(r.left, 0.5, 0.02) << "frame " << f;
    EXPECT_NEAR(r.right, 1.0, 0.002) << "frame " << f << ": the lit side is untouched";
  }
}

TEST(Lighting, FactorIsOneWithoutOptionsAndChecksItsOptions) {
  const Lighting none(LightingOptions{}, 10, 25.0, 1, 180.0, 30.0);
  for (int f = 0; f < 10; ++f) EXPECT_EQ(none.factor(f, 100.0, 120.0, 240.0), 1.0);
  const auto rejects = [](auto change) {
    LightingOptions l;
    change(l);
    EXPECT_THROW(l.Check(), std::invalid_argument);
  };
  rejects([](LightingOptions& l) { l.gain_swing = 1.0f; });
  rejects([](LightingOptions& l) { l.side_light = -0.1f; });
  rejects([](LightingOptions& l) { l.flicker = 1.5f; });
  rejects([](LightingOptions& l) { l.shadow_depth = 1.0f; });
  rejects([](LightingOptions& l) { l.gain_swing_period_s = 0.0f; });
  rejects([](LightingOptions& l) { l.shadow_fade_s = -1.0f; });
  EXPECT_THROW(Lighting(LightingOptions{}, 10, 25.0, 1, 180.0, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace face::synth
