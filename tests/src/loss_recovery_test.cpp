// Loss detection and recovery on synthetic sequences whose truth says when
// the face is hidden or replaced: an occluder crossing the face, a cut to
// another face, the face leaving the frame, and a numeric fault. Set
// CCA_TEST_VERBOSE=1 to print every frame's evidence (how the bounds below
// were measured).

#include "backend/cpu_backend.h"
#include "io/video.h"
#include "synth/background.h"
#include "synth/face_texture.h"
#include "synth/scene.h"
#include "synth/sequence.h"
#include "synth/texture_space.h"
#include "test_data.h"
#include "test_scoring.h"
#include "track/loss_check.h"
#include "train/region_visibility.h"
#include "track/tracker.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>

namespace face {
namespace {

synth::SynthOptions sequence_options(std::uint32_t seed, int frames) {
  synth::SynthOptions o;
  o.out_dir = "unused";
  o.trajectory.frames = frames;
  o.trajectory.seed = seed;
  o.trajectory.max_yaw_deg = 15.0f;
  o.degradation.noise_sigma = 2.0f;
  return o;
}

void print_frame(const char* what, int f, const TrackedFrame& t, double error) {
  if (!std::getenv("CCA_TEST_VERBOSE")) return;
  std::printf("%s f=%d nr=%.3f valid=%.2f regions=%d/%d worst=%.2f success=%d loss=%s relocated=%d retrained=%d "
              "err=%.4f\n",
              what, f, t.normalized_residual, t.valid_fraction, t.mismatched_regions, t.judged_regions,
              t.worst_region_correlation, t.success, std::string(to_string(t.loss)).c_str(), t.relocated, t.retrained,
              error);
}

std::shared_ptr<const SfiLayouts> layouts() {
  static const auto shared = SfiLayouts::build(testing::candide());
  return shared;
}

TEST(LossCheck, EachKindOfEvidenceIsNamed) {
  const TrackerOptions options;
  const Camera camera = Camera::default_for(360, 288);
  const cv::Size size(360, 288);
  TrackedFrame t;
  t.state = State::Zero();
  t.state[kTz] = 3.6f;
  t.normalized_residual = 0.2f;
  EXPECT_EQ(assess_frame(t, options, camera, size, 3.6f), LossReason::kNone);
  TrackedFrame bad = t;
  bad.state[kJawDrop] = NAN;
  EXPECT_EQ(assess_frame(bad, options, camera, size, 3.6f), LossReason::kNumeric);
  bad = t;
  bad.state[kRy] = 80.0f;
  EXPECT_EQ(assess_frame(bad, options, camera, size, 3.6f), LossReason::kImplausiblePose);
  bad = t;
  bad.state[kTz] = 3.6f * 3.0f;  // the face a third of its trained size
  EXPECT_EQ(assess_frame(bad, options, camera, size, 3.6f), LossReason::kImplausiblePose);
  bad = t;
  bad.state[kTx] = 1.9f;  // 360 · 1.9 / 3.6 = 190 px right of the centre: outside
  EXPECT_EQ(assess_frame(bad, options, camera, size, 3.6f), LossReason::kOutOfFrame);
  bad = t;
  bad.valid_fraction = 0.3f;
  EXPECT_EQ(assess_frame(bad, options, camera, size, 3.6f), LossReason::kOutOfFrame);
  bad = t;
  bad.normalized_residual = 1.35f;
  EXPECT_EQ(assess_frame(bad, options, camera, size, 3.6f), LossReason::kResidual);
  bad = t;
  bad.judged_regions = 8;
  bad.mismatched_regions = 1;
  EXPECT_EQ(assess_frame(bad, options, camera, size, 3.6f), LossReason::kResidual) << "one region hidden is enough";
}

// Region sums of x = f(x_ref) over pixels whose x_ref has the given spread.
RegionSums sums_of(const std::function<float(float, int)>& x_of, float spread, int pixels = 400) {
  ResidualStats stats;
  for (int i = 0; i < pixels; ++i) {
    const float ref = 0.5f + spread * std::sin(0.37f * static_cast<float>(i));
    stats.add(0, x_of(ref, i) - ref, ref);
  }
  return stats.cells[0];
}

TEST(LossCheck, RegionCorrelationKeepsLightAndLosesAnOccluder) {
  const RegionLossOptions options;
  // Gain and offset (light): the correlation stays 1 whatever they are.
  EXPECT_NEAR(region_correlation(sums_of([](float r, int) { return 1.4f * r + 0.05f; }, 0.1f), options), 1.0f, 1e-5f);
  EXPECT_NEAR(region_correlation(sums_of([](float r, int) { return 0.5f * r - 0.02f; }, 0.1f), options), 1.0f, 1e-5f);
  // An occluder: flat, or with a texture of its own unrelated to the face.
  EXPECT_EQ(region_correlation(sums_of([](float, int) { return 0.3f; }, 0.1f), options), 0.0f);
  EXPECT_LT(std::abs(region_correlation(sums_of([](float, int i) { return 0.4f + 0.1f * std::cos(1.9f * float(i)); }, 0.1f),
                                        options)),
            0.1f);
  // x = x_ref + noise of the same spread: 1/√2 (analytic, for a sinusoid's variance spread²/2).
  const float spread = 0.1f;
  EXPECT_NEAR(region_correlation(sums_of([&](float r, int i) { return r + spread * std::sin(2.71f * float(i) + 1.0f); },
                                         spread),
                                 options),
              1.0f / std::sqrt(2.0f), 0.03f);
  // Too flat a reference, or too few pixels: not judged.
  EXPECT_TRUE(std::isnan(region_correlation(sums_of([](float, int) { return 0.3f; }, 0.01f), options)));
  EXPECT_TRUE(std::isnan(region_correlation(sums_of([](float, int) { return 0.3f; }, 0.1f, 20), options)));
}

// The occluder rule's options are checked with the others, and the error
// names the field.
TEST(LossCheck, TheOccluderRulesOptionsAreChecked) {
  auto message = [](const TrackerOptions& o) -> std::string {
    try {
      o.Check();
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(message(TrackerOptions{}), "");
  TrackerOptions early;
  early.recovery.retrain_after_partial = early.recovery.retrain_after - 1;
  EXPECT_NE(message(early).find("retrain_after_partial"), std::string::npos) << message(early);
  TrackerOptions covered;
  covered.regions.covered_correlation = 1.0f;
  EXPECT_NE(message(covered).find("covered_correlation"), std::string::npos) << message(covered);
  covered.regions.covered_correlation = NAN;
  EXPECT_NE(message(covered).find("covered_correlation"), std::string::npos) << message(covered);
  TrackerOptions seen;
  seen.regions.min_training_visibility = 1.5f;
  EXPECT_NE(message(seen).find("min_training_visibility"), std::string::npos) << message(seen);
  TrackerOptions now;
  now.regions.min_current_visibility = -0.1f;
  EXPECT_NE(message(now).find("min_current_visibility"), std::string::npos) << message(now);
}

TEST(LossCheck, RegionsAreJudgedOneByOne) {
  ResidualStats stats;
  for (int i = 0; i < 8 * 300; ++i) {
    const int region = i % kSfiRegions;
    const int cell = cell_of_region(region, (i / kSfiRegions) % kCellsPerRegion);
    const float ref = 0.5f + 0.1f * std::sin(0.37f * static_cast<float>(i));
    // Region 3 hidden by a flat occluder, region 5 too flat to judge, the rest lit 30% brighter.
    const float x = region == 3 ? 0.2f : 1.3f * ref;
    stats.add(cell, x - ref, region == 5 ? 0.5f : ref);
  }
  TrackedFrame frame;
  match_regions(stats, RegionLossOptions{}, unseen_regions(), frame);
  EXPECT_EQ(frame.judged_regions, kSfiRegions - 1);
  EXPECT_EQ(frame.mismatched_regions, 1);
  EXPECT_EQ(frame.worst_region_correlation, 0.0f);
  RegionLossOptions off;
  off.enabled = false;
  match_regions(stats, off, unseen_regions(), frame);
  EXPECT_EQ(frame.mismatched_regions, 0);
  // Region 3 seen at a grazing angle in training (min_training_visibility):
  // not judged, so not a mismatch, but it still keeps x_ref from following.
  RegionVisibility seen = fully_seen_regions();
  seen[3] = 0.3f;
  RegionLossOptions grazing;
  grazing.min_training_visibility = 0.5f;
  match_regions(stats, grazing, unseen_regions(), frame, seen);
  EXPECT_EQ(frame.judged_regions, kSfiRegions - 2);
  EXPECT_EQ(frame.mismatched_regions, 0);
  EXPECT_GT(frame.worst_region_correlation, 0.9f);
  EXPECT_EQ(frame.worst_update_correlation, 0.0f);
  // With min_training_visibility 0 the same visibility changes nothing.
  RegionLossOptions every;
  every.min_training_visibility = 0.0f;
  match_regions(stats, every, unseen_regions(), frame, seen);
  EXPECT_EQ(frame.judged_regions, kSfiRegions - 1);
  EXPECT_EQ(frame.mismatched_regions, 1);
  // Region 3 seen squarely in training but obliquely in this frame
  // (min_current_visibility): not judged either; judged again with 0.
  RegionVisibility now = fully_seen_regions();
  now[3] = 0.3f;
  match_regions(stats, RegionLossOptions{}, unseen_regions(), frame, fully_seen_regions(), now);
  EXPECT_EQ(frame.judged_regions, kSfiRegions - 2);
  EXPECT_EQ(frame.mismatched_regions, 0);
  EXPECT_EQ(frame.worst_update_correlation, 0.0f);
  RegionLossOptions judge_now;
  judge_now.min_current_visibility = 0.0f;
  match_regions(stats, judge_now, unseen_regions(), frame, fully_seen_regions(), now);
  EXPECT_EQ(frame.mismatched_regions, 1);
}

// A region that still correlates above min_correlation, but far less than
// on the last trusted frames, mismatches (an occluder the track partly
// follows); the same correlation held for a while does not (light).
TEST(LossCheck, ASuddenFallOfARegionsCorrelationIsAMismatch) {
  ResidualStats stats;
  for (int i = 0; i < 8 * 300; ++i) {
    const float ref = 0.5f + 0.1f * std::sin(0.37f * static_cast<float>(i));
    // Region 2 half drowned in a pattern unrelated to x_ref (a fixed pseudo-random one).
    const auto hash = static_cast<std::uint32_t>(i) * 2654435761u;
    const float unrelated = static_cast<float>(hash >> 8) / static_cast<float>(1u << 24) * 2.0f - 1.0f;
    const float other = i % kSfiRegions == 2 ? 0.13f * unrelated : 0.0f;
    stats.add(cell_of_region(i % kSfiRegions, (i / kSfiRegions) % kCellsPerRegion), other, ref);
  }
  const RegionLossOptions options;
  TrackedFrame frame;
  const RegionBaseline now = match_regions(stats, options, unseen_regions(), frame);
  ASSERT_GT(now[2], options.min_correlation);
  ASSERT_LT(now[2], 1.0f - options.max_drop - 0.05f);
  EXPECT_EQ(frame.mismatched_regions, 0) << "no baseline yet: judged by min_correlation alone";

  RegionBaseline before = unseen_regions();
  before.fill(1.0f);
  match_regions(stats, options, before, frame);
  EXPECT_EQ(frame.mismatched_regions, 1) << "region 2 fell from 1 to " << now[2];

  // Followed over trusted frames, the baseline comes down to it (rate 0.1 a frame).
  for (int f = 0; f < 40; ++f) follow_regions(now, options, before);
  EXPECT_NEAR(before[2], now[2], 0.02f * (1.0f - now[2]));
  match_regions(stats, options, before, frame);
  EXPECT_EQ(frame.mismatched_regions, 0);

  // An unseen region starts at its first correlation.
  RegionBaseline fresh = unseen_regions();
  follow_regions(now, options, fresh);
  EXPECT_EQ(fresh[2], now[2]);
}

// A gradient of light across a region (each cell another gain and offset, as
// a side light gives) keeps it matching: each cell has a gain and offset of
// its own. One gain and offset for the whole region would read it as a
// mismatch. A flat occluder over part of the region still breaks it.
TEST(LossCheck, AGradientOfLightAcrossARegionKeepsItMatching) {
  const RegionLossOptions options;
  auto region_stats = [](auto&& x_of) {
    ResidualStats stats;
    for (int i = 0; i < 4 * 300; ++i) {
      const int k = i % kCellsPerRegion;
      const float ref = 0.5f + 0.07f * std::sin(0.37f * static_cast<float>(i));
      stats.add(cell_of_region(1, k), x_of(ref, k) - ref, ref);
    }
    return stats;
  };
  // Darker to the left, brighter to the right: gains 0.6 .. 1.3, offsets 0 .. 0.3.
  const ResidualStats lit = region_stats([](float ref, int k) {
    const auto step = static_cast<float>(k);
    return (0.6f + 0.23f * step) * ref + 0.1f * step;
  });
  EXPECT_LT(region_correlation(region_sums(lit, 1), options), options.min_correlation) << "one gain for the region: a mismatch";
  EXPECT_GT(pooled_region_correlation(lit, 1, options), 0.999f);
  // A flat occluder over two of the four cells.
  const ResidualStats covered = region_stats([](float ref, int k) { return k < 2 ? 0.3f : ref; });
  EXPECT_NEAR(pooled_region_correlation(covered, 1, options), 0.5f, 0.01f);
  const ResidualStats mostly = region_stats([](float ref, int k) { return k < 3 ? 0.3f : ref; });
  EXPECT_LT(pooled_region_correlation(mostly, 1, options), options.min_correlation);
  EXPECT_TRUE(std::isnan(pooled_region_correlation(lit, 2, options))) << "a region without pixels is not judged";
}

TEST(SfiRegions, GridCellsOfTheSfiRectangle) {
  const SfiLayout& pose = (*layouts())[SfiKind::kPose];
  std::vector<int> count(kSfiRegions, 0);
  for (int i = 0; i < pose.pixel_count(); ++i) {
    const int c = sfi_cell(pose, i);
    ASSERT_GE(c, 0);
    ASSERT_LT(c, kSfiCells);
    EXPECT_EQ(c % kSfiCellColumns, static_cast<int>(pose.col[i]) * kSfiCellColumns / pose.width);
    EXPECT_EQ(c / kSfiCellColumns, static_cast<int>(pose.row[i]) * kSfiCellRows / pose.height);
    const int r = region_of_cell(c);
    EXPECT_EQ(r % kSfiRegionColumns, static_cast<int>(pose.col[i]) * kSfiRegionColumns / pose.width);
    EXPECT_EQ(r / kSfiRegionColumns, static_cast<int>(pose.row[i]) * kSfiRegionRows / pose.height);
    ++count[r];
  }
  for (int r = 0; r < kSfiRegions; ++r) {
    EXPECT_GT(count[r], 200) << "region " << r << " covers part of the face";
    for (int k = 0; k < kCellsPerRegion; ++k) EXPECT_EQ(region_of_cell(cell_of_region(r, k)), r);
  }
}

// How squarely training saw each SFI_1 region (train/region_visibility.h):
// every region well seen from the front; turned 25°, the half turned away is
// seen obliquely and the other squarely, and turning the other way swaps the
// halves (Candide is left-right symmetric).
TEST(SfiRegions, ATurnedTrainingPoseSeesTheFarHalfObliquely) {
  const SfiLayout& pose = (*layouts())[SfiKind::kPose];
  const FaceGeometry geometry(testing::candide(), {});
  State b = State::Zero();
  b[kTz] = 4.0f;
  const RegionVisibility frontal = region_visibility(geometry, b, pose);
  for (int r = 0; r < kSfiRegions; ++r) {
    EXPECT_GT(frontal[r], 0.5f) << "region " << r;
    EXPECT_LT(frontal[r], 0.95f) << "region " << r << ": a face is not a plane";
  }
  b[kRy] = 25.0f;
  const RegionVisibility left = region_visibility(geometry, b, pose);
  b[kRy] = -25.0f;
  const RegionVisibility right = region_visibility(geometry, b, pose);
  // The lowest and highest visibility of the regions of one half (columns 0–1, or 2–3).
  const auto half = [](const RegionVisibility& v, bool first) {
    float lo = 1.0f, hi = 0.0f;
    for (int r = 0; r < kSfiRegions; ++r)
      if ((r % kSfiRegionColumns < kSfiRegionColumns / 2) == first) lo = std::min(lo, v[r]), hi = std::max(hi, v[r]);
    return std::pair{lo, hi};
  };
  const bool first_half_away = half(left, true).second < half(left, false).first;
  EXPECT_LT(half(left, first_half_away).second, 0.5f) << "the half turned away";
  EXPECT_GT(half(left, !first_half_away).first, 0.5f) << "the half turned towards the camera";
  for (int r = 0; r < kSfiRegions; ++r) {
    const int mirrored = (kSfiRegionColumns - 1 - r % kSfiRegionColumns) + kSfiRegionColumns * (r / kSfiRegionColumns);
    EXPECT_NEAR(left[r], right[mirrored], 0.05f) << "region " << r;
  }
}

// Trained at a turned head (23° of yaw, mid-expression, a person's own
// shape), the far half of SFI_1 holds a grazing view that the frontal views
// later never match. With every pixel trained and every region judged, most
// frames are marked lost though the track is right. By default those pixels
// get no weight in G (min_training_facing), those regions are not judged
// (min_training_visibility), and the model is trained again once the head
// has come round (reanchor_visibility): few frames lost, no worse a track.
TEST(LossRecovery, AStartAtATurnedHeadIsRetrainedOnceTheHeadComesRound) {
  synth::SynthOptions o = sequence_options(1, 100);
  o.trajectory.max_yaw_deg = 35.0f;
  o.trajectory.start_s = 7.3;
  o.own_shape = true;
  synth::SyntheticSequence seq(testing::candide(), o);
  const synth::Scene& scene = seq.scene();
  ASSERT_GT(seq.state(0)[kRy], 20.0f);
  std::vector<cv::Mat> greys;
  for (int f = 0; f < seq.frame_count(); ++f) greys.push_back(to_grey(seq.frame(f).bgr));
  struct Run {
    int lost = 0;
    double mean_error = 0;
    std::vector<int> retrained;  // frames
  };
  const auto run = [&](const TrackerOptions& options, const char* label) {
    MultiTracker tracker(options, std::make_unique<CpuBackend>(layouts()), layouts());
    tracker.add_stream(scene.geometry(), scene.camera(), seq.state(0), greys[0]);
    Run r;
    for (int f = 1; f < seq.frame_count(); ++f) {
      const TrackedFrame t = tracker.track(std::span<const cv::Mat>(&greys[f], 1))[0];
      const double error = testing::vertex_error(scene.geometry(), scene.camera(), t.state, seq.state(f));
      print_frame(label, f, t, error);
      r.lost += !t.success;
      r.mean_error += error / (seq.frame_count() - 1);
      if (t.retrained) r.retrained.push_back(f);
    }
    EXPECT_EQ(tracker.retrain_count(0), static_cast<int>(r.retrained.size()));
    return r;
  };
  TrackerOptions every;
  every.min_training_facing = 0.0f;
  every.regions.min_training_visibility = 0.0f;
  every.regions.reanchor_visibility = 0.0f;
  const Run judged = run(every, "turned, every pixel and region");
  const Run defaults = run(TrackerOptions{}, "turned, defaults");
  if (std::getenv("CCA_TEST_VERBOSE"))
    std::printf("lost %d / %d of %d frames, mean error %.4f / %.4f, retrained at %d\n", judged.lost, defaults.lost,
                seq.frame_count() - 1, judged.mean_error, defaults.mean_error,
                defaults.retrained.empty() ? -1 : defaults.retrained[0]);
  EXPECT_TRUE(judged.retrained.empty());
  EXPECT_LT(defaults.lost, judged.lost / 2);
  EXPECT_LT(defaults.lost, seq.frame_count() / 5);
  // Measured: 69 and 0 of 99 frames lost, 2.7% and 1.1% of the face width.
  EXPECT_LT(defaults.mean_error, 0.8 * judged.mean_error);
  // Once, where the head faces the camera again (reanchor_visibility 0.55
  // is reached within about 10° of frontal).
  ASSERT_EQ(defaults.retrained.size(), 1u);
  EXPECT_LT(std::abs(seq.state(defaults.retrained[0])[kRy]), 10.0f);
}

// A frontal start whose head turns far (to 30-35° of yaw): the regions on
// the side turned away are then seen obliquely, and their smeared view of
// what x_ref saw squarely correlates poorly. Judged, they mark frames lost
// whose track is right; by default (min_current_visibility) a frame whose
// regions mismatch is judged again without them.
TEST(LossRecovery, AHeadTurnedFarFromAFrontalStartIsNotMarkedLost) {
  synth::SynthOptions o = sequence_options(5, 150);
  o.trajectory.max_yaw_deg = 35.0f;  // reaches 30° near frame 120
  o.degradation.noise_sigma = 0.0f;  // with noise the regions' fall from their own level marks some frames too
  synth::SyntheticSequence seq(testing::candide(), o);
  const synth::Scene& scene = seq.scene();
  ASSERT_LT(std::abs(seq.state(0)[kRy]), 1.0f);
  std::vector<cv::Mat> greys;
  for (int f = 0; f < seq.frame_count(); ++f) greys.push_back(to_grey(seq.frame(f).bgr));
  struct Run {
    int lost = 0;
    double mean_error = 0;
  };
  auto run = [&](const TrackerOptions& options) {
    MultiTracker tracker(options, std::make_unique<CpuBackend>(layouts()), layouts());
    tracker.add_stream(scene.geometry(), scene.camera(), seq.state(0), greys[0]);
    Run r;
    for (int f = 1; f < seq.frame_count(); ++f) {
      const TrackedFrame t = tracker.track(std::span<const cv::Mat>(&greys[static_cast<std::size_t>(f)], 1))[0];
      const double error = testing::vertex_error(scene.geometry(), scene.camera(), t.state, seq.state(f));
      print_frame("turned far", f, t, error);
      r.lost += !t.success;
      r.mean_error += error / (seq.frame_count() - 1);
    }
    return r;
  };
  TrackerOptions judge_now;
  judge_now.regions.min_current_visibility = 0.0f;
  const Run judged = run(judge_now), defaults = run(TrackerOptions{});
  if (std::getenv("CCA_TEST_VERBOSE"))
    std::printf("lost %d / %d of %d frames, mean error %.4f / %.4f\n", judged.lost, defaults.lost,
                seq.frame_count() - 1, judged.mean_error, defaults.mean_error);
  // Measured: 19 and 0 frames lost, 0.58% and 0.57% of the face width.
  EXPECT_GE(judged.lost, 10) << "every region judged, the turn is marked lost (else this test shows nothing)";
  EXPECT_LE(defaults.lost, 2);
  EXPECT_LT(defaults.mean_error, 0.01);
  EXPECT_LT(defaults.mean_error, 1.1 * judged.mean_error);
}

// A frontal start sees every region squarely: nothing is retrained, and the
// pixels left out of training are few.
TEST(LossRecovery, AFrontalStartIsNotRetrained) {
  synth::SynthOptions o = sequence_options(1, 60);
  o.trajectory.max_yaw_deg = 35.0f;
  synth::SyntheticSequence seq(testing::candide(), o);
  const synth::Scene& scene = seq.scene();
  ASSERT_LT(std::abs(seq.state(0)[kRy]), 1.0f);
  MultiTracker tracker(TrackerOptions{}, std::make_unique<CpuBackend>(layouts()), layouts());
  tracker.add_stream(scene.geometry(), scene.camera(), seq.state(0), to_grey(seq.frame(0).bgr));
  for (int f = 1; f < seq.frame_count(); ++f) {
    const cv::Mat grey = to_grey(seq.frame(f).bgr);
    EXPECT_FALSE(tracker.track(std::span<const cv::Mat>(&grey, 1))[0].retrained) << "frame " << f;
  }
  EXPECT_EQ(tracker.retrain_count(0), 0);
}

// An occluder 80% of the face wide crosses it. Without a detector the
// tracker waits at its last trusted state and picks the face up again by
// itself; with one that keeps finding the face behind the occluder (the
// truth, the worst case), it must not retrain on the occluded face.
void track_through_occluder(bool with_relocator) {
  synth::SynthOptions o = sequence_options(31, 120);
  o.degradation.occlusion = true;
  o.degradation.occlusion_start = 0.35f;
  o.degradation.occlusion_end = 0.65f;
  o.degradation.occlusion_size = 0.8f;
  synth::SyntheticSequence seq(testing::candide(), o);
  const synth::Scene& scene = seq.scene();
  MultiTracker tracker(TrackerOptions{}, std::make_unique<CpuBackend>(layouts()), layouts());
  tracker.add_stream(scene.geometry(), scene.camera(), seq.state(0), to_grey(seq.frame(0).bgr));
  int f = 1;
  if (with_relocator) tracker.set_relocator([&](int, const cv::Mat&) -> std::optional<State> { return seq.state(f); });
  int heavy = 0, heavy_lost = 0, clear_after = 0, clear_after_good = 0;
  for (; f < seq.frame_count(); ++f) {
    const synth::SynthFrame frame = seq.frame(f);
    const cv::Mat grey = to_grey(frame.bgr);
    const TrackedFrame t = tracker.track(std::span<const cv::Mat>(&grey, 1))[0];
    const double error = testing::vertex_error(scene.geometry(), scene.camera(), t.state, seq.state(f));
    print_frame(with_relocator ? "occluded+relocator" : "occluded", f, t, error);
    // Measured (seed 31): lost on every frame with ≥ 32% of the face hidden
    // (residual 1.0–1.3, or under half of SFI_1 usable); success again from
    // 30% down; 0.1–0.3% error once the occluder has passed.
    if (frame.occluded_fraction >= 0.4f) {
      ++heavy;
      heavy_lost += !t.success;
    }
    if (f >= 85) {  // the occluder left the face at frame 78
      ++clear_after;
      clear_after_good += t.success && error < 0.01;
    }
  }
  ASSERT_GT(heavy, 5);
  if (with_relocator) {
    // Restarted at the truth behind the occluder, 3 of 9 such frames reach a
    // residual of 0.88–0.89, under the 0.9 threshold (the talking face's
    // hardest tracked frame reaches 0.79; docs/TRACKING.md).
    EXPECT_GE(2 * heavy_lost, heavy) << "most frames with ≥ 40% of the face hidden must be marked lost";
  } else {
    EXPECT_EQ(heavy_lost, heavy) << "frames with ≥ 40% of the face hidden must be marked lost";
  }
  EXPECT_EQ(clear_after_good, clear_after) << "after the occluder the track must be back within 1% of the face width";
  EXPECT_EQ(tracker.retrain_count(0), 0) << "an occluder must not be learned";
}

TEST(LossRecovery, OccluderIsFlaggedAndTrackingResumesAfterIt) { track_through_occluder(false); }
TEST(LossRecovery, OccluderIsNotLearnedWhenTheDetectorFindsTheFaceBehindIt) { track_through_occluder(true); }

// An occluder (0.8 face widths) while the light changes (gain
// ±30%, a side light ±40%), with the brightness rows (the default; without
// them the light alone puts the track 5% off): the frames it covers
// are marked lost, no other frame is, and the track is back within 5 frames
// of it leaving. The light alone makes the global residual exceed what the
// occluder does; the regions tell them apart. With a relocator that finds
// the face behind the occluder on every frame (the truth, the worst case),
// the light keeps every relocated frame's residual above the retrain
// threshold: the regions, partly covered, must still keep the occluder from
// being learned (RecoveryOptions::retrain_after_partial).
struct LitOccluder {
  float gain_period_s = 3.0f;
  float occluder_size = 0.8f;  // of the face width
  float noise = 0.0f;          // grey levels
};
void track_lit_occluder(bool with_relocator, const LitOccluder& scenario) {
  synth::SynthOptions o = sequence_options(57, 80);
  o.degradation.noise_sigma = scenario.noise;
  o.degradation.lighting.gain_swing = 0.3f;
  o.degradation.lighting.gain_swing_period_s = scenario.gain_period_s;
  o.degradation.lighting.side_light = 0.4f;
  o.degradation.lighting.side_light_period_s = 4.0f;
  o.degradation.occlusion = true;
  o.degradation.occlusion_start = 0.5f;
  o.degradation.occlusion_end = 0.625f;  // frames 40–50
  o.degradation.occlusion_size = scenario.occluder_size;
  synth::SyntheticSequence seq(testing::candide(), o);
  const synth::Scene& scene = seq.scene();
  MultiTracker tracker(TrackerOptions{}, std::make_unique<CpuBackend>(layouts()), layouts());
  tracker.add_stream(scene.geometry(), scene.camera(), seq.state(0), to_grey(seq.frame(0).bgr));
  int f = 1;
  if (with_relocator) tracker.set_relocator([&](int, const cv::Mat&) -> std::optional<State> { return seq.state(f); });
  int covered = 0, covered_lost = 0, false_alarms = 0, last_covered = -1, bad_after = 0;
  for (; f < seq.frame_count(); ++f) {
    const synth::SynthFrame frame = seq.frame(f);
    const cv::Mat grey = to_grey(frame.bgr);
    const TrackedFrame t = tracker.track(std::span<const cv::Mat>(&grey, 1))[0];
    const double error = testing::vertex_error(scene.geometry(), scene.camera(), t.state, seq.state(f));
    print_frame(with_relocator ? "lit occluder+relocator" : "lit occluder", f, t, error);
    if (frame.occluded_fraction > 0.0f) last_covered = f;
    // Measured (seed 57): 4 of the 6 frames with ≥ 20% of the face hidden
    // lost (the other two: worst region correlation 0.64, 0.67), none else.
    if (frame.occluded_fraction >= 0.2f) {
      ++covered;
      covered_lost += !t.success;
    }
    if (frame.occluded_fraction == 0.0f) {
      false_alarms += !t.success;
      if (last_covered >= 0 && f > last_covered + 5) bad_after += !(error < 0.02);
    }
  }
  ASSERT_GT(covered, 3);
  EXPECT_GE(3 * covered_lost, 2 * covered) << "most frames with ≥ 20% of the face hidden must be marked lost";
  EXPECT_EQ(false_alarms, 0) << "light alone must not mark a frame lost";
  EXPECT_EQ(bad_after, 0) << "5 frames after the occluder the track must be within 2% of the face width";
  EXPECT_EQ(tracker.retrain_count(0), 0) << "an occluder must not be learned";
}

TEST(LossRecovery, OccluderUnderChangingLightIsFlaggedAndNothingElse) { track_lit_occluder(false, LitOccluder{}); }
// An occluder as wide as the face (frames 40–50, 1.3–1.7 s) at the gain's
// peak (1.3 at 1.5 s), under σ = 4 noise: the light takes every SFI's
// residual above the retrain threshold on the relocated frames, and before
// retrain_after_partial two retrains learned the occluder here.
TEST(LossRecovery, OccluderUnderChangingLightIsNotLearnedWhenTheDetectorFindsTheFace) {
  track_lit_occluder(true, LitOccluder{.gain_period_s = 6.0f, .occluder_size = 1.0f, .noise = 4.0f});
}

// A cut to another, smaller face in dimmer light: lost at once; the
// relocator (the truth off by a typical landmark-fit error, standing in for
// the face detector) restarts the stream there, and since the new face does
// not match the old reference, it is retrained and tracked on.
TEST(LossRecovery, CutToAnotherFaceIsRelocatedAndRetrained) {
  synth::SyntheticSequence a(testing::candide(), sequence_options(41, 40));
  synth::SynthOptions ob = sequence_options(42, 120);
  ob.face_px = 90.0f;
  synth::SyntheticSequence b(testing::candide(), ob);
  const synth::Scene& scene = a.scene();
  MultiTracker tracker(TrackerOptions{}, std::make_unique<CpuBackend>(layouts()), layouts());
  tracker.add_stream(scene.geometry(), scene.camera(), a.state(0), to_grey(a.frame(0).bgr));
  constexpr int kCut = 40;
  int f = 1;
  int relocations = 0;
  tracker.set_relocator([&](int, const cv::Mat&) -> std::optional<State> {
    ++relocations;
    if (f < kCut) return std::nullopt;
    State found = b.state(f);
    found[kRy] += 3.0f;
    found[kTx] += 0.02f * scene.geometry().face_width();
    return found;
  });
  int first_lost = -1, retrained_at = -1, good_after = 0;
  for (; f < 100; ++f) {
    const bool cut = f >= kCut;
    cv::Mat bgr = cut ? b.frame(f).bgr : a.frame(f).bgr;
    if (cut) bgr.convertTo(bgr, -1, 0.55);  // the light is dimmer after the cut
    const cv::Mat grey = to_grey(bgr);
    const TrackedFrame t = tracker.track(std::span<const cv::Mat>(&grey, 1))[0];
    const double error = testing::vertex_error(scene.geometry(), scene.camera(), t.state, cut ? b.state(f) : a.state(f));
    print_frame("cut", f, t, error);
    if (!cut) {
      EXPECT_TRUE(t.success) << "frame " << f << " before the cut";
    }
    if (!t.success && first_lost < 0) first_lost = f;
    if (t.retrained && retrained_at < 0) retrained_at = f;
    // The relocated start is off by 3° of yaw and 2% of the face width, and
    // the retrained model starts there: 2.2–3.4% measured.
    if (f >= kCut + 10) good_after += t.success && error < 0.04;
  }
  EXPECT_EQ(first_lost, kCut) << "the cut must be noticed on its first frame";
  EXPECT_EQ(relocations, retrained_at - kCut) << "the relocator runs on every lost frame until the retrain";
  EXPECT_EQ(tracker.retrain_count(0), 1);
  EXPECT_GE(retrained_at, kCut + 1 + TrackerOptions{}.recovery.retrain_after - 1);
  EXPECT_LE(retrained_at, kCut + 6);
  EXPECT_EQ(good_after, 100 - (kCut + 10)) << "tracked within 4% of the face width after the retrain";
}

// The head moves sideways out of the picture and back; a relocator (the
// truth, standing in for the detector) finds it once it is back inside.
// Coming back at 0.1 face widths per frame, the frame after the relocation
// starts from a new detection too (MultiTracker's redetect): from the
// relocated frame's result, with no motion to predict from, the brightness
// rows' G ended 4.7% behind and relocated and lost frames alternated.
TEST(LossRecovery, FaceLeavingTheFrameIsFlagged) {
  const CandideModel& model = testing::candide();
  const auto space = synth::TextureSpace::for_model(model);
  synth::Scene scene(model, std::vector<float>(model.shape_units.size(), 0.0f),
                     synth::procedural_face_texture(model, space, 5),
                     synth::procedural_background(cv::Size(360, 288), 5), Camera::default_for(360, 288));
  const State rest = scene.rest_state(120.0f);
  cv::Mat frame;
  auto grey_at = [&](const State& b) {
    scene.render(b, frame);
    return to_grey(frame);
  };
  MultiTracker tracker(TrackerOptions{}, std::make_unique<CpuBackend>(layouts()), layouts());
  tracker.add_stream(scene.geometry(), scene.camera(), rest, grey_at(rest));
  const float width = scene.geometry().face_width();
  State b = rest;
  int step = 0;
  tracker.set_relocator([&](int, const cv::Mat&) -> std::optional<State> {
    if (step > 8) return std::nullopt;  // a detector needs most of the face in view
    return b;
  });
  for (int f = 1; f <= 60; ++f) {
    // 0.1 face widths per frame out to 3 face widths (the face's centre
    // leaves the 360 px frame at 1.5), then straight back in.
    step = f <= 30 ? f : 60 - f;
    b = rest;
    b[kTx] += 0.1f * width * static_cast<float>(step);
    const cv::Mat grey = grey_at(b);
    const TrackedFrame t = tracker.track(std::span<const cv::Mat>(&grey, 1))[0];
    print_frame("leaving", f, t, testing::vertex_error(scene.geometry(), scene.camera(), t.state, b));
    if (step >= 20) {
      EXPECT_FALSE(t.success) << "frame " << f << ": the face is out of the frame";
    }
    if (step <= 5) {
      EXPECT_TRUE(t.success) << "frame " << f << ": the face is well inside";
    }
  }
}

// The CPU backend, but returning NaN updates and states on request, as a
// numerical blow-up would.
class FaultyBackend : public TrackingBackend {
 public:
  explicit FaultyBackend(std::shared_ptr<const SfiLayouts> layouts) : cpu_(std::move(layouts)) {}
  bool poison = false;

  std::string name() const override { return "faulty cpu"; }
  using TrackingBackend::add_stream;  // and with its geometry
  int add_stream(const TrainedFace& face) override { return cpu_.add_stream(face); }
  void set_frame(int stream, const cv::Mat& grey) override { cpu_.set_frame(stream, grey); }
  void solve(StageModel model, std::span<const int> streams, std::span<const PatchMaps* const> maps,
             std::span<Eigen::VectorXf> deltas) override {
    cpu_.solve(model, streams, maps, deltas);
    if (poison)
      for (auto& d : deltas) d.setConstant(NAN);
  }
  void residual_stats(SfiKind sfi, std::span<const int> streams, std::span<const PatchMaps* const> maps,
                      std::span<ResidualStats> stats) override {
    cpu_.residual_stats(sfi, streams, maps, stats);
  }
  void update_reference(SfiKind sfi, std::span<const int> streams, std::span<const PatchMaps* const> maps,
                        float alpha) override {
    cpu_.update_reference(sfi, streams, maps, alpha);
  }
  std::vector<float> reference(int stream, SfiKind sfi) const override { return cpu_.reference(stream, sfi); }
  void set_geometry(int stream, const FaceGeometry& geometry, const Camera& camera, cv::Size size) override {
    cpu_.set_geometry(stream, geometry, camera, size);
  }
  cv::Mat frame_buffer(int stream, cv::Size size) override { return cpu_.frame_buffer(stream, size); }
  void submit(std::span<const FrameRequest> batch, const BatchSettings& settings) override {
    cpu_.submit(batch, settings);
  }
  std::span<const FrameResult> collect() override {
    const std::span<const FrameResult> real = cpu_.collect();
    results_.assign(real.begin(), real.end());
    if (poison)
      for (FrameResult& r : results_) r.state.setConstant(NAN);
    return results_;
  }

 private:
  CpuBackend cpu_;
  std::vector<FrameResult> results_;
};

TEST(LossRecovery, NumericFaultKeepsTheLastGoodStateAndRecovers) {
  synth::SyntheticSequence seq(testing::candide(), sequence_options(51, 12));
  const synth::Scene& scene = seq.scene();
  auto backend = std::make_unique<FaultyBackend>(layouts());
  FaultyBackend* faulty = backend.get();
  MultiTracker tracker(TrackerOptions{}, std::move(backend), layouts());
  tracker.add_stream(scene.geometry(), scene.camera(), seq.state(0), to_grey(seq.frame(0).bgr));
  for (int f = 1; f < seq.frame_count(); ++f) {
    faulty->poison = f == 6;
    const cv::Mat grey = to_grey(seq.frame(f).bgr);
    const State before = tracker.state(0);
    const TrackedFrame t = tracker.track(std::span<const cv::Mat>(&grey, 1))[0];
    if (f == 6) {
      EXPECT_FALSE(t.success);
      EXPECT_EQ(t.loss, LossReason::kNumeric);
      EXPECT_TRUE(tracker.state(0).allFinite());
      EXPECT_EQ(tracker.state(0), before) << "the state must fall back to where the frame started";
    } else {
      EXPECT_TRUE(t.success) << "frame " << f << ": " << to_string(t.loss) << ", worst region "
                             << t.worst_region_correlation << ", residual " << t.normalized_residual;
      // Frame 7 starts from frame 5's state: two frames of motion to catch up.
      EXPECT_LT(testing::vertex_error(scene.geometry(), scene.camera(), t.state, seq.state(f)), 0.02) << "frame " << f;
    }
  }
}

}  // namespace
}  // namespace face
