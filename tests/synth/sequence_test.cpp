// Whole synthetic sequences: determinism, truth against an independent
// projection, occlusion bookkeeping, written files, photo textures.

#include "../src/test_data.h"
#include "geometry/pose.h"
#include "io/init_json.h"
#include "io/track_csv.h"
#include "io/video.h"
#include "synth/face_texture.h"
#include "synth/photo_texture.h"
#include "synth/people.h"
#include "synth/sequence.h"
#include "synth/texture_space.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace face::synth {
namespace {

SynthOptions small_options(std::uint32_t seed) {
  SynthOptions o;
  o.out_dir = "unused";
  o.trajectory.frames = 12;
  o.trajectory.seed = seed;
  o.trajectory.max_yaw_deg = 30.0f;
  o.degradation.noise_sigma = 3.0f;
  o.degradation.gain_drift = 0.1f;
  o.degradation.occlusion = true;
  return o;
}

class TempDir {
 public:
  TempDir()
      : path_(std::filesystem::temp_directory_path() /
              ("cca_synth_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter_++))) {
    std::filesystem::remove_all(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  const std::filesystem::path& path() const { return path_; }

 private:
  static inline int counter_ = 0;
  std::filesystem::path path_;
};

TEST(SyntheticSequence, SameSeedGivesIdenticalFramesOtherSeedOther) {
  SyntheticSequence a(testing::candide(), small_options(5)), b(testing::candide(), small_options(5)),
      c(testing::candide(), small_options(6));
  for (int f : {0, 5, 6, 11}) {
    const SynthFrame fa = a.frame(f), fb = b.frame(f), fc = c.frame(f);
    ASSERT_EQ(fa.bgr.size(), cv::Size(360, 288));
    EXPECT_EQ(cv::norm(fa.bgr, fb.bgr, cv::NORM_INF), 0.0) << "frame " << f;
    EXPECT_EQ(a.state(f), b.state(f));
    EXPECT_GT(cv::norm(fa.bgr, fc.bgr, cv::NORM_L1) / static_cast<double>(fa.bgr.total()), 5.0) << "frame " << f;
  }
}

TEST(SyntheticSequence, TruthVerticesAreTheContractsProjectionOfTheTruthState) {
  const CandideModel& model = testing::candide();
  SyntheticSequence sequence(model, small_options(9));
  const Camera camera = Camera::default_for(360, 288);
  std::vector<int> units;
  for (const auto& u : kTrackedUnits) units.push_back(u.unit_index);
  for (int f = 0; f < sequence.frame_count(); f += 3) {
    const State& b = sequence.state(f);
    // X = R·F·p + t, u = f·X/Z + c, with the deformed model from CandideModel.
    const std::vector<float> values(b.data() + kPoseSize, b.data() + kStateSize);
    const std::vector<Vec3> p = model.deformed({}, units, values);
    const Eigen::Matrix3f r = rotation_from_degrees(b[kRx], b[kRy], b[kRz]);
    const Vec3 t(b[kTx], b[kTy], b[kTz]);
    const SynthFrame frame = sequence.frame(f);
    ASSERT_EQ(frame.vertices_in_image.size(), p.size());
    for (size_t v = 0; v < p.size(); ++v) {
      const Vec3 x = r * Vec3(p[v].x(), -p[v].y(), -p[v].z()) + t;
      const Eigen::Vector2f expected(camera.focal_px * x.x() / x.z() + camera.cx,
                                     camera.focal_px * x.y() / x.z() + camera.cy);
      ASSERT_LT((frame.vertices_in_image[v] - expected).norm(), 1e-3f) << "frame " << f << " vertex " << v;
    }
  }
}

// --own-shape: the one face is a person of its own (the shape units several
// faces get), and the truth is the contract's projection of that person.
TEST(SyntheticSequence, AnOwnShapeIsThePersonsAndTheTruthFollowsIt) {
  const CandideModel& model = testing::candide();
  SynthOptions options = small_options(9);
  options.own_shape = true;
  SyntheticSequence sequence(model, options);
  const std::vector<float>& shape = sequence.scene().person(0).shape_units();
  ASSERT_EQ(shape.size(), model.shape_units.size());
  EXPECT_EQ(shape, random_shape_units(model, options.trajectory.seed));
  std::vector<int> units;
  for (const auto& u : kTrackedUnits) units.push_back(u.unit_index);
  const State& b = sequence.state(4);
  const std::vector<float> values(b.data() + kPoseSize, b.data() + kStateSize);
  const std::vector<Vec3> own = model.deformed(shape, units, values), mean = model.deformed({}, units, values);
  const Camera camera = Camera::default_for(360, 288);
  const Eigen::Matrix3f r = rotation_from_degrees(b[kRx], b[kRy], b[kRz]);
  const SynthFrame frame = sequence.frame(4);
  double moved = 0;
  for (size_t v = 0; v < own.size(); ++v) {
    const Vec3 x = r * Vec3(own[v].x(), -own[v].y(), -own[v].z()) + Vec3(b[kTx], b[kTy], b[kTz]);
    const Eigen::Vector2f expected(camera.focal_px * x.x() / x.z() + camera.cx, camera.focal_px * x.y() / x.z() + camera.cy);
    ASSERT_LT((frame.vertices_in_image[v] - expected).norm(), 1e-3f) << "vertex " << v;
    moved = std::max(moved, static_cast<double>((own[v] - mean[v]).norm()));
  }
  EXPECT_GT(moved, 0.01) << "a shape other than the mean face's";
}

TEST(SyntheticSequence, OccluderHidesTheFaceOnlyDuringItsRange) {
  SynthOptions options = small_options(3);
  options.trajectory.frames = 50;
  options.degradation.occlusion_start = 0.4f;
  options.degradation.occlusion_end = 0.6f;
  SyntheticSequence sequence(testing::candide(), options);
  float most = 0.0f;
  for (int f = 0; f < 50; ++f) {
    const float hidden = sequence.frame(f).occluded_fraction;
    if (f < 20 || f > 30) {
      EXPECT_EQ(hidden, 0.0f) << "frame " << f;
    }
    most = std::max(most, hidden);
  }
  EXPECT_GT(most, 0.15f);
  EXPECT_LT(most, 0.8f);  // partial
}

TEST(SyntheticSequence, WritesLosslessVideoAndContractFiles) {
  TempDir dir;
  SynthOptions options = small_options(4);
  options.trajectory.frames = 6;
  options.out_dir = dir.path() / "out";
  options.codec = OutputCodec::kLossless;
  const auto video_path = write_synthetic_sequence(testing::candide(), options);
  EXPECT_EQ(video_path, options.out_dir / "video.avi");
  SyntheticSequence expected(testing::candide(), options);

  VideoReader video(video_path);
  cv::Mat frame;
  int f = 0;
  for (; video.read(frame); ++f) EXPECT_EQ(cv::norm(frame, expected.frame(f).bgr, cv::NORM_INF), 0.0) << f;
  EXPECT_EQ(f, 6);

  const auto rows = read_track_csv(options.out_dir / "truth.csv");
  ASSERT_EQ(rows.size(), 6u);
  // One face: the columns it always had, none of the several-face ones.
  std::ifstream truth(options.out_dir / "truth.csv");
  std::string header;
  std::getline(truth, header);
  EXPECT_NE(header.find(",y_112,occluded,occluded_fraction"), std::string::npos) << header;
  for (const TrackRow& row : rows) {
    EXPECT_EQ(row.face_id, 0);               // TrackRow's defaults without the columns
    EXPECT_EQ(row.visible_fraction, 1.0f);
    EXPECT_TRUE(row.success);
    EXPECT_EQ(row.confidence, 1.0f);
    EXPECT_NEAR(row.timestamp, row.frame / 25.0, 1e-9);
    EXPECT_LT((row.state - expected.state(row.frame)).cwiseAbs().maxCoeff(), 1e-5f);
    EXPECT_EQ(row.vertices_in_image.size(), 113u);
  }
  const InitSpec init = read_init_json(options.out_dir / "init.json");
  ASSERT_TRUE(init.camera && init.pose && init.vertices_2d && init.shape_units);
  EXPECT_EQ(init.camera->focal_px, 360.0f);
  EXPECT_EQ(init.shape_units->size(), 14u);
  EXPECT_NEAR(init.pose->tz, expected.state(0)[kTz], 1e-5f);
  for (int k = 0; k < kAnimationSize; ++k) EXPECT_TRUE(init.animation_units[k].has_value());
  ASSERT_EQ(init.vertices_2d->size(), 113u);
  for (size_t v = 0; v < 113; ++v) EXPECT_LT(((*init.vertices_2d)[v] - rows[0].vertices_in_image[v]).norm(), 1e-3f);
  // Nothing but the outputs: no temporaries left.
  int files = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(options.out_dir)) ++files;
  EXPECT_EQ(files, 3);
}

TEST(PhotoTexture, RecoversTheTextureOfARenderedFace) {
  const CandideModel& model = testing::candide();
  SynthOptions options = small_options(8);
  options.degradation = {};
  options.face_px = 170.0f;
  SyntheticSequence sequence(model, options);
  const SynthFrame photo = sequence.frame(0);
  const TextureSpace space = TextureSpace::for_model(model);
  const cv::Mat original = procedural_face_texture(model, space, 8);
  const cv::Mat recovered = photo_texture(model, space, photo.bgr, photo.vertices_in_image);
  // Compare where the frontal face is seen; the photo has 170/256 of the
  // texture's resolution, so fine grain is lost but not the face.
  cv::Mat a, b;
  cv::GaussianBlur(original, a, cv::Size(), 2.0);
  cv::GaussianBlur(recovered, b, cv::Size(), 2.0);
  const cv::Rect face_box(30, 100, space.width - 60, space.height - 160);
  EXPECT_LT(cv::norm(a(face_box), b(face_box), cv::NORM_L1) / static_cast<double>(face_box.area() * 3), 6.0);
}

TEST(PhotoTexture, LandmarksThatCannotBeFittedAreNamed) {
  TempDir dir;
  std::filesystem::create_directories(dir.path());
  const auto json_path = dir.path() / "init.json", photo_path = dir.path() / "photo.png";
  nlohmann::json j;
  j["landmarks68"] = std::vector<std::array<float, 2>>(68, {10.0f, 10.0f});
  std::ofstream(json_path) << j.dump();
  cv::imwrite(photo_path.string(), cv::Mat(64, 64, CV_8UC3, cv::Scalar(90, 120, 200)));
  const CandideModel& model = testing::candide();
  try {
    photo_texture_from_files(model, TextureSpace::for_model(model), photo_path, json_path);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    // 68 copies of one point: degenerate.
    EXPECT_NE(std::string(e.what()).find("cannot place the mesh"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(json_path.string()), std::string::npos) << e.what();
  }
}

TEST(SynthOptions, CheckRejectsNonsense) {
  const auto rejects = [](auto change) {
    SynthOptions o;
    o.out_dir = "x";
    change(o);
    EXPECT_THROW(o.Check(), std::invalid_argument);
  };
  rejects([](SynthOptions& o) { o.out_dir.clear(); });
  rejects([](SynthOptions& o) { o.width = 63; });
  rejects([](SynthOptions& o) { o.face_px = 250.0f; });  // taller than the 288-pixel frame
  rejects([](SynthOptions& o) { o.texture_photo = "face.png"; });
  rejects([](SynthOptions& o) { o.trajectory.frames = -3; });
  rejects([](SynthOptions& o) { o.degradation.noise_sigma = -1.0f; });
  rejects([](SynthOptions& o) { o.degradation.occlusion_end = 0.2f; });
  rejects([](SynthOptions& o) { o.degradation.lighting.gain_swing = 1.5f; });
  rejects([](SynthOptions& o) { o.focal_px = 10.0f; });
  rejects([](SynthOptions& o) { o.texture_vertices.assign(113, Eigen::Vector2f::Zero()); });  // no photo
}

}  // namespace
}  // namespace face::synth
