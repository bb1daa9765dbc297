// The Haar path: a box, no landmarks, so a frontal Candide face is placed in
// it by the framing of detect/box_pose.h, which is measured here on the
// synthetic face.
#include "../src/test_data.h"
#include "detect/auto_init.h"
#include "detect/box_pose.h"
#include "detect/detector_files.h"
#include "detect/haar_detector.h"
#include "io/video.h"
#include "synthetic_faces.h"

#include <gtest/gtest.h>

#include <cmath>

namespace face {
namespace {

TEST(BoxPose, FramingOfInvertsPoseFromBox) {
  const Camera camera = Camera::default_for(360, 288);
  const cv::Rect box(97, 61, 131, 131);
  const BoxFraming framing{0.83f, -0.04f, 0.12f};
  const Pose pose = pose_from_box(box, framing, 1.2f, camera);
  EXPECT_EQ(pose.rx, 0.0f);
  EXPECT_GT(pose.tz, 0.0f);
  const BoxFraming back = framing_of(box, pose, 1.2f, camera);
  EXPECT_NEAR(back.width_ratio, framing.width_ratio, 1e-5);
  EXPECT_NEAR(back.centre_dx, framing.centre_dx, 1e-5);
  EXPECT_NEAR(back.centre_dy, framing.centre_dy, 1e-5);
  EXPECT_THROW(pose_from_box(cv::Rect(0, 0, 0, 10), framing, 1.2f, camera), std::invalid_argument);
}

TEST(BoxPose, HaarFramingIsTheOneMeasuredOnTheSyntheticFace) {
  HaarDetector haar(locate_haar_cascade());
  double sum[3] = {0, 0, 0}, lo[3] = {1e9, 1e9, 1e9}, hi[3] = {-1e9, -1e9, -1e9};
  int n = 0;
  for (std::uint32_t seed : {1u, 7u, 11u}) {
    testing::SyntheticFaces faces(seed);
    for (float face_px : {100.0f, 130.0f, 160.0f})
      for (float shift : {-0.3f, 0.0f, 0.3f}) {
        const State truth = faces.state(face_px, 0, 0, 0, shift);
        const auto found = haar.detect(to_grey(faces.render(truth)));
        ASSERT_TRUE(found) << "seed " << seed << ", " << face_px << " px, shift " << shift;
        const BoxFraming f = framing_of(found->box, pose_of(truth), faces.scene().geometry().face_width(), faces.camera());
        const double values[3] = {f.width_ratio, f.centre_dx, f.centre_dy};
        for (int k = 0; k < 3; ++k) {
          sum[k] += values[k];
          lo[k] = std::min(lo[k], values[k]);
          hi[k] = std::max(hi[k], values[k]);
        }
        ++n;
      }
  }
  const char* names[3] = {"width_ratio", "centre_dx", "centre_dy"};
  const double constants[3] = {kHaarFraming.width_ratio, kHaarFraming.centre_dx, kHaarFraming.centre_dy};
  for (int k = 0; k < 3; ++k) {
    std::printf("%-12s mean %.3f, range %.3f .. %.3f over %d frames\n", names[k], sum[k] / n, lo[k], hi[k], n);
    EXPECT_NEAR(sum[k] / n, constants[k], 0.02) << names[k] << ": re-measure kHaarFraming";
  }
}

TEST(BoxPose, HaarPlacesAFrontalFaceNearTheTruth) {
  AutoInitOptions options;
  options.detector = DetectorKind::kHaar;
  AutoInitializer init(testing::candide(), options);
  for (std::uint32_t seed : {3u, 5u}) {
    testing::SyntheticFaces faces(seed);
    for (const auto& [face_px, ry, shift] : {std::tuple{120.0f, 0.0f, 0.0f}, {110.0f, 10.0f, 0.2f}, {150.0f, -8.0f, -0.2f}}) {
      const State truth = faces.state(face_px, 0, ry, 0, shift);
      const auto found = init.initialize(faces.render(truth));
      ASSERT_TRUE(found) << init.why_not();
      EXPECT_EQ(found->detector, "haar");
      EXPECT_FALSE(found->detection.landmarks68);
      const auto error = testing::mesh_error(testing::mesh_of(found->face), faces.vertices(truth));
      std::printf("haar seed %u, %.0f px, ry %.0f, shift %.1f: rms %.3f max %.3f of the face width, %.1f ms\n", seed,
                  face_px, ry, shift, error.rms, error.max, found->detect_ms);
      // Measured: rms 0.018 .. 0.063, max 0.022 .. 0.120 of the face width
      // (the box's size jitter sets the depth; the yaw is not seen at all).
      EXPECT_LT(error.rms, 0.12);
      EXPECT_LT(error.max, 0.25);
    }
  }
}

}  // namespace
}  // namespace face
