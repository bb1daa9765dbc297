// Brightness changes in SFI space (train/photometric.h): the projection takes
// out exactly the changes its basis spans and nothing else, training rows of
// brightness changes carry a zero target, and a tracker trained or run with
// them does not read a change of light as motion.
#include "backend/cpu_backend.h"
#include "synth/sequence.h"
#include "test_data.h"
#include "test_scoring.h"
#include "train/photometric.h"
#include "track/photometric_backend.h"
#include "track/tracker.h"
#include "matchers.h"

#include <gtest/gtest.h>

#include <algorithm>

#include <opencv2/imgproc.hpp>

#include <functional>
#include <random>

namespace face {
namespace {

struct Sfi {
  std::shared_ptr<const SfiLayouts> layouts = SfiLayouts::build(testing::candide());
  const SfiLayout& layout = (*layouts)[SfiKind::kPose];
  SfiPhotometry photometry = SfiPhotometry::build(layout, testing::candide());
  std::vector<float> x_ref;
  std::vector<std::uint8_t> valid;

  Sfi() {
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> grey(0.1f, 0.9f);
    const int n = layout.pixel_count();
    x_ref.resize(n);
    valid.resize(n);
    for (int i = 0; i < n; ++i) {
      valid[i] = i % 17 != 3;  // some pixels not sampled
      x_ref[i] = valid[i] ? grey(rng) : 0.0f;
    }
  }
  // r = L(x_ref) − x_ref with L(x) = (1 + g(u, v))·x + o(u) at the valid pixels.
  std::vector<float> change(const std::function<float(float, float)>& gain, const std::function<float(float)>& offset) const {
    std::vector<float> r(x_ref.size(), 0.0f);
    for (size_t i = 0; i < r.size(); ++i)
      if (valid[i]) r[i] = gain(photometry.u[i], photometry.v[i]) * x_ref[i] + offset(photometry.u[i]);
    return r;
  }
  double rms(const std::vector<float>& r) const {
    double s = 0;
    for (float e : r) s += double(e) * e;
    return std::sqrt(s / static_cast<double>(r.size()));
  }
};

TEST(Photometry, PixelsCoverTheFaceFromSideToSide) {
  const Sfi sfi;
  const auto [lo, hi] = std::minmax_element(sfi.photometry.u.begin(), sfi.photometry.u.end());
  EXPECT_LT(*lo, -0.8f);
  EXPECT_GT(*hi, 0.8f);
  EXPECT_GE(*lo, -1.01f);
  EXPECT_LE(*hi, 1.01f);
}

TEST(Photometry, EachBasisRemovesExactlyTheChangesItSpans) {
  const Sfi sfi;
  const auto gain_offset = sfi.change([](float, float) { return 0.25f; }, [](float) { return -0.07f; });
  const auto gradient = sfi.change([](float u, float v) { return 0.1f + 0.3f * u - 0.2f * v; }, [](float u) { return 0.05f * u; });
  const auto side = sfi.change([](float u, float) { return 0.1f + 0.3f * u; }, [](float u) { return 0.05f * u; });
  const auto bands = sfi.change([](float u, float) { return u < -1.0f / 3.0f ? -0.3f : (u > 1.0f / 3.0f ? 0.2f : 0.05f); },
                                [](float) { return 0.0f; });
  const auto projected = [&](PhotometricBasis basis, std::vector<float> r) {
    project_out_brightness(basis, sfi.photometry, sfi.x_ref, sfi.valid, r);
    return sfi.rms(r);
  };
  const double before = sfi.rms(gradient);
  ASSERT_GT(before, 0.05);
  EXPECT_LT(projected(PhotometricBasis::kGainOffset, gain_offset), 1e-5);
  EXPECT_LT(projected(PhotometricBasis::kGradient, gain_offset), 1e-5);
  EXPECT_LT(projected(PhotometricBasis::kRegions, gain_offset), 1e-5);
  EXPECT_LT(projected(PhotometricBasis::kGradient, gradient), 1e-5);
  EXPECT_GT(projected(PhotometricBasis::kGainOffset, gradient), 0.2 * before) << "a gradient is not a gain";
  EXPECT_LT(projected(PhotometricBasis::kRegions, bands), 1e-5);
  EXPECT_LT(projected(PhotometricBasis::kSideGradient, gain_offset), 1e-5);
  EXPECT_LT(projected(PhotometricBasis::kSideGradient, side), 1e-5);
  EXPECT_LT(projected(PhotometricBasis::kGradient, side), 1e-5);
  EXPECT_GT(projected(PhotometricBasis::kSideGradient, gradient), 0.2 * before) << "nor is one from top to bottom";
  EXPECT_EQ(projected(PhotometricBasis::kNone, gradient), before);
}

TEST(Photometry, ProjectionKeepsWhatTheBasisCannotExplainAndIsIdempotent) {
  const Sfi sfi;
  std::mt19937 rng(9);
  std::normal_distribution<float> noise(0.0f, 0.05f);
  std::vector<float> motion(sfi.x_ref.size(), 0.0f);
  for (size_t i = 0; i < motion.size(); ++i)
    if (sfi.valid[i]) motion[i] = noise(rng);
  // A structure-like residual plus a brightness change: the change goes, the rest stays.
  std::vector<float> r = sfi.change([](float u, float) { return 0.2f + 0.1f * u; }, [](float) { return 0.03f; });
  for (size_t i = 0; i < r.size(); ++i) r[i] += motion[i];
  project_out_brightness(PhotometricBasis::kGradient, sfi.photometry, sfi.x_ref, sfi.valid, r);
  std::vector<float> twice = r;
  project_out_brightness(PhotometricBasis::kGradient, sfi.photometry, sfi.x_ref, sfi.valid, twice);
  double diff = 0, kept = 0;
  for (size_t i = 0; i < r.size(); ++i) {
    diff = std::max(diff, double(std::abs(twice[i] - r[i])));
    kept += double(r[i] - motion[i]) * (r[i] - motion[i]);
    if (!sfi.valid[i]) {
      EXPECT_EQ(r[i], 0.0f);
    }
  }
  EXPECT_LT(diff, 1e-6);
  // Six directions of thousands: the noise loses almost nothing.
  EXPECT_LT(std::sqrt(kept / static_cast<double>(r.size())), 0.1 * sfi.rms(motion));
}

TEST(Photometry, TrainingRowsAreBrightnessChangesWithZeroTargets) {
  const Sfi sfi;
  PhotometricOptions options;
  options.augment_states = 40;
  options.augment_basis = PhotometricBasis::kGainOffset;
  const BrightnessTraining training(options, SfiKind::kPose, sfi.layout, testing::candide());
  ASSERT_EQ(training.rows(), 40);
  const cca::LowRankRows factored = training.factored_rows(sfi.x_ref, 1, 6);
  ASSERT_EQ(factored.rows(), 40);
  EXPECT_EQ(factored.basis.rows(), 2) << "a gain and an offset";
  EXPECT_EQ(factored.targets.rows(), 40);
  EXPECT_EQ(factored.targets.cols(), 6);
  EXPECT_EQ(factored.targets.cwiseAbs().maxCoeff(), 0.0);
  const Eigen::MatrixXf inputs = factored.materialized();
  double largest = 0;
  for (int row = 0; row < 40; ++row) {
    std::vector<float> r(inputs.cols());
    for (Eigen::Index i = 0; i < inputs.cols(); ++i) r[i] = inputs(row, i);
    largest = std::max(largest, sfi.rms(r));
    project_out_brightness(PhotometricBasis::kGainOffset, sfi.photometry, sfi.x_ref, sfi.valid, r);
    EXPECT_LT(sfi.rms(r), 1e-5) << "row " << row << " is a gain and offset";
  }
  EXPECT_GT(largest, 0.05) << "and not a zero row";
  PhotometricOptions bad = options;
  bad.augment_basis = PhotometricBasis::kNone;
  EXPECT_THROW(bad.Check(), std::invalid_argument);
  EXPECT_THROW(parse_photometric_basis("sunlight"), std::invalid_argument);
  for (const PhotometricBasis basis : {PhotometricBasis::kNone, PhotometricBasis::kGainOffset, PhotometricBasis::kGradient,
                                       PhotometricBasis::kSideGradient, PhotometricBasis::kRegions})
    EXPECT_EQ(parse_photometric_basis(photometric_basis_name(basis)), basis);
  EXPECT_EQ(basis_for(PhotometricBasis::kGradient, SfiKind::kPose), PhotometricBasis::kGradient);
  EXPECT_EQ(basis_for(PhotometricBasis::kGradient, SfiKind::kLowerFace), PhotometricBasis::kSideGradient);
  EXPECT_EQ(basis_for(PhotometricBasis::kRegions, SfiKind::kUpperFace), PhotometricBasis::kGainOffset);
}

// The factors training uses (brightness_training_factors) give the rows the
// pixel-by-pixel formula gives, for every kind of change and with a basis
// projected out of them, to float rounding.
TEST(Photometry, FactoredTrainingRowsAreThePixelByPixelRows) {
  const Sfi sfi;
  for (const PhotometricBasis augment : {PhotometricBasis::kGainOffset, PhotometricBasis::kGradient,
                                         PhotometricBasis::kSideGradient, PhotometricBasis::kRegions}) {
    for (const PhotometricBasis normalize : {PhotometricBasis::kNone, PhotometricBasis::kGainOffset}) {
      SCOPED_TRACE(::testing::Message() << photometric_basis_name(augment) << ", normalize "
                                        << photometric_basis_name(normalize));
      PhotometricOptions options;
      options.augment_states = 30;
      options.augment_basis = augment;
      options.normalize = normalize;
      const Eigen::MatrixXf rows = brightness_training_rows(options, sfi.photometry, sfi.x_ref, 30, 9);
      const cca::LowRankRows factored = brightness_training_factors(options, sfi.photometry, sfi.x_ref, 30, 9, 3);
      EXPECT_LE(factored.basis.rows(), 6);
      // Gain rows with gain projected out are ~0: compare on x_ref's scale.
      const float scale = *std::max_element(sfi.x_ref.begin(), sfi.x_ref.end());
      if (normalize == PhotometricBasis::kNone) {
        EXPECT_GT(rows.cwiseAbs().maxCoeff(), 0.01f * scale) << "not zero rows";
      }
      EXPECT_LT((factored.materialized() - rows).cwiseAbs().maxCoeff(), 1e-6f * scale);
    }
  }
}

// A frame of the synthetic face at b0 with its grey levels scaled: the face has not moved.
struct BrighterFrame {
  synth::SyntheticSequence sequence;
  cv::Mat first, brighter;
  explicit BrighterFrame(float gain) : sequence(testing::candide(), options()) {
    cv::cvtColor(sequence.frame(0).bgr, first, cv::COLOR_BGR2GRAY);
    first.convertTo(brighter, CV_8U, gain, -8.0);
  }
  static synth::SynthOptions options() {
    synth::SynthOptions o;
    o.out_dir = "unused";
    o.trajectory.frames = 1;
    o.trajectory.seed = 12;
    return o;
  }
};

double motion_read(const BrighterFrame& f, const TrackerOptions& options, std::unique_ptr<TrackingBackend> backend) {
  const FaceGeometry geometry(testing::candide(), {});
  const State b0 = f.sequence.state(0);
  const auto layouts = SfiLayouts::build(testing::candide());
  Tracker tracker(geometry, f.sequence.scene().camera(), b0, f.first, options, layouts, std::move(backend));
  return testing::vertex_error(geometry, f.sequence.scene().camera(), tracker.track(f.brighter).state, b0);
}

TEST(PhotometricTracking, ABrighterStillFaceIsNotReadAsMotion) {
  const BrighterFrame frame(1.25f);
  TrackerOptions plain;
  plain.variant = 1;
  plain.photometric.augment_states = 0;
  const double without = motion_read(frame, plain, nullptr);
  TrackerOptions augmented = plain;
  augmented.photometric.augment_states = 150;
  const double trained = motion_read(frame, augmented, nullptr);
  TrackerOptions normalized = plain;
  normalized.photometric.normalize = PhotometricBasis::kGainOffset;
  const auto layouts = SfiLayouts::build(testing::candide());
  const double projected = motion_read(
      frame, normalized,
      std::make_unique<PhotometricCpuBackend>(layouts, testing::candide(),
                                              PhotometricBackendOptions{PhotometricBasis::kGainOffset, PhotometricBasis::kGainOffset}));
  std::printf("a 25%% brighter still face read as motion: plain %.4f, trained %.4f, projected %.4f face widths\n",
              without, trained, projected);
  EXPECT_GT(without, 0.01) << "the plain residual reads light as motion (else this test shows nothing)";
  EXPECT_LT(trained, without / 3);
  EXPECT_LT(projected, 0.002);
}

// A light sweep (gain ±30%, a side light ±40% sweeping across the face,
// both within 3 s) tracked with the brightness rows (--photometric-train 200):
// within 1.5% of the face width on average and 4% on every frame, no frame
// marked lost.
TEST(PhotometricTracking, BrightnessRowsTrackALightSweep) {
  synth::SynthOptions o;
  o.out_dir = "unused";
  o.trajectory.frames = 60;
  o.trajectory.seed = 23;
  o.trajectory.max_yaw_deg = 15.0f;
  o.degradation.noise_sigma = 2.0f;
  o.degradation.lighting.gain_swing = 0.3f;
  o.degradation.lighting.gain_swing_period_s = 2.0f;
  o.degradation.lighting.side_light = 0.4f;
  o.degradation.lighting.side_light_period_s = 3.0f;
  synth::SyntheticSequence seq(testing::candide(), o);
  const synth::Scene& scene = seq.scene();
  const auto layouts = SfiLayouts::build(testing::candide());
  cv::Mat grey;
  cv::cvtColor(seq.frame(0).bgr, grey, cv::COLOR_BGR2GRAY);
  TrackerOptions options;
  options.photometric.augment_states = 200;
  Tracker tracker(scene.geometry(), scene.camera(), seq.state(0), grey, options, layouts);
  double sum = 0, worst = 0;
  int lost = 0;
  for (int f = 1; f < seq.frame_count(); ++f) {
    cv::cvtColor(seq.frame(f).bgr, grey, cv::COLOR_BGR2GRAY);
    const TrackedFrame t = tracker.track(grey);
    const double error = testing::vertex_error(scene.geometry(), scene.camera(), t.state, seq.state(f));
    sum += error;
    worst = std::max(worst, error);
    lost += !t.success;
  }
  const double mean = sum / (seq.frame_count() - 1);
  std::printf("light sweep, brightness rows: mean %.4f, worst %.4f face widths, %d lost\n", mean, worst, lost);
  EXPECT_LT(mean, 0.015);
  EXPECT_LT(worst, 0.04);
  EXPECT_EQ(lost, 0);
}

// A still face lit from one side (its grey levels scaled by 1 + 0.4·u
// across the face, u from −1 at one edge to 1 at the other): the mouth and
// eye models, trained with side-to-side gradients (kSideGradient), do not
// read it as an expression; trained with gains and offsets only they did.
TEST(PhotometricTracking, LightFromOneSideIsNotReadAsAnExpression) {
  const BrighterFrame still(1.0f);
  const FaceGeometry geometry(testing::candide(), {});
  const State b0 = still.sequence.state(0);
  const Camera& camera = still.sequence.scene().camera();
  std::vector<Eigen::Vector2f> vertices;
  geometry.vertices_in_image(b0, camera, vertices);
  float lo = 1e9f, hi = -1e9f;
  for (const auto& p : vertices) lo = std::min(lo, p.x()), hi = std::max(hi, p.x());
  cv::Mat lit = still.first.clone();
  for (int y = 0; y < lit.rows; ++y)
    for (int x = 0; x < lit.cols; ++x) {
      const float u = std::clamp((2.0f * static_cast<float>(x) - lo - hi) / (hi - lo), -1.0f, 1.0f);
      lit.at<std::uint8_t>(y, x) = cv::saturate_cast<std::uint8_t>(lit.at<std::uint8_t>(y, x) * (1.0f + 0.4f * u));
    }
  const auto layouts = SfiLayouts::build(testing::candide());
  const auto expression_read = [&](const TrackerOptions& options) {
    Tracker tracker(geometry, camera, b0, still.first, options, layouts);
    State b = b0;
    for (int f = 0; f < 10; ++f) b = tracker.track(lit).state;  // the same frame until it settles
    return (b - b0).tail<kAnimationSize>().cwiseAbs().maxCoeff();
  };
  TrackerOptions gains_only;
  gains_only.photometric.augment_basis = PhotometricBasis::kGainOffset;
  const double with_gradients = expression_read(TrackerOptions{});
  const double without = expression_read(gains_only);
  std::printf("side light read as an expression (largest unit): gradient rows %.3f, gain rows only %.3f\n",
              with_gradients, without);
  EXPECT_GT(without, 0.1) << "gains alone read the side light as an expression (else this test shows nothing)";
  EXPECT_LT(with_gradients, without / 3);
  // Measured: 0.002; 0.069 with gains and offsets alone in the mouth and eye models.
  EXPECT_LT(with_gradients, 0.02);
}

TEST(PhotometricTracking, PrototypeBackendWithoutABasisIsTheScalarCpuBackend) {
  const BrighterFrame frame(1.1f);
  TrackerOptions options;
  const auto layouts = SfiLayouts::build(testing::candide());
  CpuBackendOptions scalar;
  scalar.simd = CpuSimd::kOff;
  scalar.threads = 1;
  const FaceGeometry geometry(testing::candide(), {});
  const Camera& camera = frame.sequence.scene().camera();
  Tracker reference(geometry, camera, frame.sequence.state(0), frame.first, options, layouts,
                    std::make_unique<CpuBackend>(layouts, scalar));
  Tracker prototype(geometry, camera, frame.sequence.state(0), frame.first, options, layouts,
                    std::make_unique<PhotometricCpuBackend>(layouts, testing::candide(), PhotometricBackendOptions{}));
  for (int f = 0; f < 3; ++f) {
    const TrackedFrame a = reference.track(frame.brighter), b = prototype.track(frame.brighter);
    EXPECT_THAT(a.state, testing::MaxAbsDiffWithin(b.state, 1e-4f)) << "frame " << f;
    EXPECT_NEAR(a.normalized_residual, b.normalized_residual, 1e-5f);
  }
}

}  // namespace
}  // namespace face
