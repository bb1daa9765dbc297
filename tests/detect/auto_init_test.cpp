// --init auto on the synthetic face: dlib's detector and landmarks, fitted
// through resolve_init, put the Candide mesh where the truth is; a frame
// without a face gives "no face" (an empty optional), never an exception.
#include "../src/scoped_env.h"
#include "../src/test_data.h"
#include "detect/auto_init.h"
#include "detect/detector_files.h"
#include "synth/sequence.h"
#include "synthetic_faces.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <map>
#include <memory>
#include <random>
#include <span>
#include <string>

namespace face {
namespace {

using testing::candide;
using testing::mesh_error;
using testing::mesh_of;
using testing::SyntheticFaces;

// One initializer per detector kind for the whole test program: dlib's
// predictor takes seconds to load.
AutoInitializer& initializer(DetectorKind kind) {
  static std::map<DetectorKind, std::unique_ptr<AutoInitializer>> made;
  auto& slot = made[kind];
  if (!slot) {
    AutoInitOptions options;
    options.detector = kind;
    slot = std::make_unique<AutoInitializer>(candide(), options);
  }
  return *slot;
}

struct PoseCase {
  const char* name;
  float face_px, rx, ry, rz, shift, jaw_drop;
};

class DlibAutoInit : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!dlib_built_in()) GTEST_SKIP() << "built without dlib (CCA_WITH_DLIB)";
  }
};

TEST_F(DlibAutoInit, FitsTheSyntheticFaceAtSeveralPoses) {
  const PoseCase cases[] = {
      {"frontal", 120, 0, 0, 0, 0, 0},      {"yaw left", 120, 0, 15, 0, 0, 0},   {"yaw right", 120, 0, -15, 0, 0, 0},
      {"pitch", 120, 10, 0, 0, 0, 0},       {"roll", 120, 0, 0, 12, 0, 0},       {"small, shifted", 90, 0, 5, 0, 0.4f, 0},
      {"large", 160, -5, 0, 0, 0, 0},       {"mouth open", 120, 0, 0, 0, 0, 0.5f},
  };
  for (std::uint32_t seed : {1u, 7u}) {
    SyntheticFaces faces(seed);
    for (const PoseCase& c : cases) {
      State truth = faces.state(c.face_px, c.rx, c.ry, c.rz, c.shift);
      truth[kJawDrop] = c.jaw_drop;
      // kAuto: dlib is what auto picks when it is built in.
      const auto found = initializer(DetectorKind::kAuto).initialize(faces.render(truth));
      ASSERT_TRUE(found) << c.name << ", seed " << seed << ": " << initializer(DetectorKind::kAuto).why_not();
      const auto error = mesh_error(mesh_of(found->face), faces.vertices(truth));
      std::printf("%-16s seed %u: rms %.3f max %.3f of the face width, fit rms %.2f px, ry %.1f (true %.1f), "
                  "detect %.1f ms, fit %.1f ms\n",
                  c.name, seed, error.rms, error.max, found->face.fit_rms_px, found->face.state[kRy], c.ry,
                  found->detect_ms, found->fit_ms);
      EXPECT_EQ(found->detector, "dlib");
      EXPECT_TRUE(initializer(DetectorKind::kAuto).note().empty());
      // Measured over these 16 frames: rms 0.030 .. 0.065, max 0.074 .. 0.179
      // of the face width (worst: eye corners, jaw contour, forehead; dlib's
      // points sit off Candide's vertices on this texture by up to 0.07, e.g.
      // eye corners 36/45 and mid-brows 19/24 lie inward).
      EXPECT_LT(error.rms, 0.09) << c.name << ", seed " << seed;
      EXPECT_LT(error.max, 0.25) << c.name << ", seed " << seed;
    }
  }
}

// The first second of a synthetic sequence (small motion, expressions): the
// start fitted to all 25 frames' landmarks lies within a bound of the truth,
// and no farther than the start from frame 0 alone.
TEST_F(DlibAutoInit, SeveralFramesStartWithinABoundOfTheTruth) {
  synth::SynthOptions o;
  o.out_dir = "unused";
  o.trajectory.frames = 25;
  o.trajectory.seed = 4;
  o.trajectory.max_yaw_deg = 10.0f;
  o.trajectory.max_pitch_deg = 5.0f;
  o.trajectory.max_roll_deg = 5.0f;
  synth::SyntheticSequence sequence(candide(), o);
  std::vector<cv::Mat> frames;
  for (int f = 0; f < 25; ++f) frames.push_back(sequence.frame(f).bgr);
  std::vector<Eigen::Vector2f> truth;
  sequence.scene().geometry().vertices_in_image(sequence.state(0), sequence.scene().camera(), truth);
  AutoInitializer& init = initializer(DetectorKind::kDlib);
  const auto one = init.initialize_sequence(std::span(frames).first(1));
  const auto all = init.initialize_sequence(frames);
  ASSERT_TRUE(one && all) << init.why_not();
  EXPECT_EQ(init.frames_used(), 25);
  const auto e1 = mesh_error(mesh_of(one->face), truth), e25 = mesh_error(mesh_of(all->face), truth);
  std::printf("start from frame 0: rms %.4f; from 25 frames: rms %.4f of the face width (pitch %.1f, %.1f)\n", e1.rms,
              e25.rms, one->face.state[kRx], all->face.state[kRx]);
  // Measured: rms 0.03-0.04 on this face (dlib's points sit off Candide's vertices on it).
  EXPECT_LT(e25.rms, 0.06);
  EXPECT_LT(e25.rms, 1.1 * e1.rms);
  EXPECT_LT(std::abs(all->face.state[kRx]), 8.0f);
  EXPECT_LT(std::abs(all->face.state[kRy]), 5.0f);
}

TEST(AutoInit, NoFaceInABlankOrNoiseFrameIsAnEmptyResult) {
  cv::Mat blank(288, 360, CV_8UC3, cv::Scalar(128, 128, 128));
  cv::Mat noise(288, 360, CV_8UC3);
  cv::setRNGSeed(3);
  cv::randu(noise, cv::Scalar::all(0), cv::Scalar::all(255));
  cv::Mat smooth_noise;
  cv::GaussianBlur(noise, smooth_noise, cv::Size(0, 0), 3.0);
  for (DetectorKind kind : {DetectorKind::kHaar, DetectorKind::kAuto}) {
    AutoInitializer& init = initializer(kind);
    for (const cv::Mat* frame : {&blank, &noise, &smooth_noise}) {
      EXPECT_FALSE(init.initialize(*frame)) << init.detector().name();
      EXPECT_NE(init.why_not().find("no face"), std::string::npos) << init.why_not();
    }
  }
}

// A detector whose landmarks are scattered points: no Candide face fits them.
class ScatteredLandmarks final : public FaceDetector {
 public:
  std::string_view name() const override { return "scattered"; }
  std::vector<FaceDetection> detect_all(const cv::Mat&) override {
    std::mt19937 random(11);
    std::uniform_real_distribution<float> u(100.0f, 260.0f);
    FaceDetection d{cv::Rect(100, 60, 160, 160), std::vector<Eigen::Vector2f>(68)};
    for (auto& p : *d.landmarks68) p = {u(random), u(random) - 40.0f};
    return {d};
  }
};

TEST(AutoInit, LandmarksThatFitNoFaceAreNoFace) {
  AutoInitializer init(candide(), std::make_unique<ScatteredLandmarks>());
  EXPECT_FALSE(init.initialize(cv::Mat(288, 360, CV_8UC1, cv::Scalar(0))));
  EXPECT_NE(init.why_not().find("scattered"), std::string::npos) << init.why_not();
  EXPECT_EQ(init.why_not().find("no face"), std::string::npos) << init.why_not();
}

TEST(DetectorChoice, AMissingPredictorIsNamedAndAutoFallsBackToHaar) {
  const testing::ScopedEnv env("CCA_DLIB_SHAPE_PREDICTOR", "/nonexistent/predictor.dat");
  try {
    make_detector(DetectorKind::kDlib);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(dlib_built_in() ? "/nonexistent/predictor.dat" : "libdlib-dev"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << "one line: " << what;
  }
  const DetectorChoice fallback = make_detector(DetectorKind::kAuto);
  EXPECT_EQ(fallback.detector->name(), "haar");
  EXPECT_NE(fallback.note.find(dlib_built_in() ? "predictor" : "no dlib"), std::string::npos) << fallback.note;
}

TEST(DetectorChoice, NamesParse) {
  EXPECT_EQ(parse_detector_kind("auto"), DetectorKind::kAuto);
  EXPECT_EQ(parse_detector_kind("dlib"), DetectorKind::kDlib);
  EXPECT_EQ(parse_detector_kind("haar"), DetectorKind::kHaar);
  EXPECT_THROW(parse_detector_kind("sonar"), std::invalid_argument);
}

}  // namespace
}  // namespace face
