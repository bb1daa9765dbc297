// --init auto on the paper's talking face (frame 0 of the FGNet video, when
// ../shared/data has it), against the hand-placed docs/examples/franck-init.json.
#include "../src/test_data.h"
#include "detect/auto_init.h"
#include "io/init_json.h"
#include "io/video.h"
#include "synthetic_faces.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace face {
namespace {

using testing::candide;
using testing::mesh_error;
using testing::mesh_of;
using testing::MeshError;

class TalkingFace : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::filesystem::path video = std::filesystem::path(CCA_SHARED_DATA_DIR) / "talking-face-franck.webm";
    if (!std::filesystem::exists(video)) GTEST_SKIP() << "no talking-face video at " << video;
    VideoReader reader(video);
    ASSERT_TRUE(reader.read(frame_));
    hand_ = resolve_init(read_init_json(std::filesystem::path(CCA_SOURCE_DIR) / "docs/examples/franck-init.json"),
                         candide(), frame_.size());
  }
  MeshError against_hand(DetectorKind kind) {
    AutoInitOptions options;
    options.detector = kind;
    AutoInitializer init(candide(), options);
    const auto found = init.initialize(frame_);
    EXPECT_TRUE(found) << init.why_not();
    if (!found) return {1, 1};
    fit_rms_px_ = found->face.fit_rms_px;
    const MeshError error = mesh_error(mesh_of(found->face), mesh_of(hand_));
    std::printf("%s: %.1f ms, fit rms %.2f px, mesh against the hand init: rms %.3f max %.3f of the face width\n",
                init.detector().name().data(), found->detect_ms, found->face.fit_rms_px, error.rms, error.max);
    return error;
  }
  cv::Mat frame_;
  InitialFace hand_;
  float fit_rms_px_ = 0;
};

TEST_F(TalkingFace, DlibLandmarksFitNearTheHandPlacedInit) {
  if (!dlib_built_in()) GTEST_SKIP() << "built without dlib (CCA_WITH_DLIB)";
  // Measured: fit rms 2.14 px (the hand init's own fit: 2.64 px); mesh rms
  // 0.077, max 0.224 of the face width from the hand init, most of it a pitch
  // difference (rx -19° against -4°: pitch is weakly fixed by 2-D landmarks).
  const MeshError error = against_hand(DetectorKind::kDlib);
  EXPECT_LT(fit_rms_px_, 4.0f);
  EXPECT_LT(error.rms, 0.12);
  EXPECT_LT(error.max, 0.35);
}

TEST_F(TalkingFace, HaarBoxPlacesAFaceNearTheHandPlacedInit) {
  // Measured: mesh rms 0.078, max 0.136 of the face width from the hand init
  // (the framing measured on the synthetic face holds on this real one).
  const MeshError error = against_hand(DetectorKind::kHaar);
  EXPECT_LT(error.rms, 0.16);
  EXPECT_LT(error.max, 0.3);
}

}  // namespace
}  // namespace face
