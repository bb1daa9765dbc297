// cca_tracker's public API on a synthetic sequence: every way in (file,
// cv::Mat, raw buffers with a stride, several streams, INIT.json as a file, as
// text, as vertices) gives the same numbers, and every misuse a clear Error.
#include "cca_tracker/cca_tracker.h"
#include "error_of.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace {

namespace ct = cca_tracker;
using cca_tracker::testing::error_of;

constexpr int kFrames = 6;

// One synthetic sequence for the whole suite (cca-synth: video.mp4, init.json).
class Api : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = std::filesystem::temp_directory_path() / ("cca_api_test_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    const std::string command = std::string("'") + CCA_SYNTH_EXE + "' --out '" + (dir_ / "seq").string() +
                                "' --frames " + std::to_string(kFrames) + " --seed 11 >/dev/null 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
    cv::VideoCapture video((dir_ / "seq/video.mp4").string());
    for (cv::Mat frame; video.read(frame);) frames_.push_back(frame.clone());
    ASSERT_EQ(static_cast<int>(frames_.size()), kFrames);
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(dir_); }

  static std::string video() { return (dir_ / "seq/video.mp4").string(); }
  static std::string init() { return (dir_ / "seq/init.json").string(); }
  static ct::Options cpu() {
    ct::Options o;
    o.backend = "cpu";
    return o;
  }
  static const ct::Model& model() {
    static const ct::Model m;  // the locator: ../shared/data/candide3.wfm
    return m;
  }
  static void expect_same(const ct::FrameResult& a, const ct::FrameResult& b) {
    EXPECT_EQ(a.frame, b.frame);
    EXPECT_EQ(a.success, b.success);
    EXPECT_EQ(a.confidence, b.confidence);
    EXPECT_EQ(a.pose, b.pose) << "frame " << a.frame;
    EXPECT_EQ(a.animation, b.animation) << "frame " << a.frame;
    ASSERT_EQ(a.vertices.size(), b.vertices.size());
    for (size_t v = 0; v < a.vertices.size(); ++v) {
      EXPECT_EQ(a.vertices[v].x, b.vertices[v].x) << "frame " << a.frame << " vertex " << v;
      EXPECT_EQ(a.vertices[v].y, b.vertices[v].y) << "frame " << a.frame << " vertex " << v;
    }
  }

  static inline std::filesystem::path dir_;
  static inline std::vector<cv::Mat> frames_;
};

TEST_F(Api, TracksAVideoFileFrameByFrame) {
  const ct::VideoTrack track = ct::track_video(video(), ct::Start::init_file(init()), model(), cpu());
  ASSERT_EQ(static_cast<int>(track.frames.size()), kFrames);
  EXPECT_FALSE(track.ended_early);
  EXPECT_EQ(track.backend.rfind("cpu", 0), 0u) << track.backend;
  EXPECT_EQ(model().vertex_count(), 113);
  for (int f = 0; f < kFrames; ++f) {
    const ct::FrameResult& r = track.frames[f];
    EXPECT_EQ(r.frame, f);
    EXPECT_TRUE(r.success) << "frame " << f << ": " << ct::to_string(r.loss);
    EXPECT_GT(r.confidence, 0.5f);
    EXPECT_EQ(r.vertices.size(), 113u);
    EXPECT_GT(r.pose[5], 1.0f);  // in front of the camera
    const auto width = static_cast<float>(track.width), height = static_cast<float>(track.height);
    for (const ct::Point2& p : r.vertices)
      EXPECT_TRUE(p.x > 0 && p.x < width && p.y > 0 && p.y < height) << p.x << ", " << p.y;
  }
  EXPECT_EQ(ct::animation_unit_names()[1], "jaw_drop");
  EXPECT_EQ(ct::pose_names()[0], "pose_Rx");
}

TEST_F(Api, MatsStridedBuffersAndTheFileGiveTheSameNumbers) {
  const ct::VideoTrack file = ct::track_video(video(), ct::Start::init_file(init()), model(), cpu());
  std::ifstream in(init());
  std::stringstream json;
  json << in.rdbuf();

  ct::Tracker mats(model(), cpu());
  mats.add_stream(ct::Start::init_file(init()), frames_[0]);
  ct::Tracker buffers(model(), cpu());
  // Grey rows with 13 bytes of padding after each, in a buffer of our own.
  auto padded = [](const cv::Mat& bgr, std::vector<std::uint8_t>& storage) {
    cv::Mat grey;
    cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
    const int stride = grey.cols + 13;
    storage.assign(static_cast<size_t>(stride) * grey.rows, 0xAB);
    for (int y = 0; y < grey.rows; ++y) std::memcpy(&storage[static_cast<size_t>(y) * stride], grey.ptr(y), grey.cols);
    return ct::GreyImage{storage.data(), grey.cols, grey.rows, stride};
  };
  std::vector<std::uint8_t> storage;
  buffers.add_stream(ct::Start::init_json(json.str()), padded(frames_[0], storage));
  expect_same(mats.latest(0), file.frames[0]);
  expect_same(buffers.latest(0), file.frames[0]);
  for (int f = 1; f < kFrames; ++f) {
    expect_same(mats.track(frames_[f]), file.frames[f]);
    expect_same(buffers.track(padded(frames_[f], storage)), file.frames[f]);
  }
}

TEST_F(Api, StreamsOfOneTrackerMatchTheirOwnRuns) {
  // Stream 1 sees the video mirrored: a different face track than stream 0's.
  std::vector<cv::Mat> mirrored;
  for (const cv::Mat& f : frames_) mirrored.push_back(f.clone());
  for (cv::Mat& f : mirrored) cv::flip(f, f, 1);
  ct::Tracker alone(model(), cpu());
  alone.add_stream(ct::Start::automatic(), mirrored[0]);

  ct::Tracker both(model(), cpu());
  EXPECT_EQ(both.add_stream(ct::Start::init_file(init()), frames_[0]), 0);
  EXPECT_EQ(both.add_stream(ct::Start::automatic(), mirrored[0]), 1);
  EXPECT_EQ(both.stream_count(), 2);
  expect_same(both.latest(1), alone.latest(0));
  const ct::VideoTrack file = ct::track_video(video(), ct::Start::init_file(init()), model(), cpu());
  for (int f = 1; f < kFrames; ++f) {
    const cv::Mat pair[] = {frames_[f], mirrored[f]};
    const std::vector<ct::FrameResult> results = both.track(pair);
    ASSERT_EQ(results.size(), 2u);
    expect_same(results[0], file.frames[f]);
    expect_same(results[1], alone.track(mirrored[f]));
  }
  // The mirrored face turns the other way.
  EXPECT_NEAR(both.latest(1).pose[1], -both.latest(0).pose[1], 3.0f);
}

TEST_F(Api, StartsFromTheVerticesOfAFrame) {
  const ct::VideoTrack file = ct::track_video(video(), ct::Start::init_file(init()), model(), cpu(), 2);
  ASSERT_EQ(file.frames.size(), 2u);
  ct::Tracker tracker(model(), cpu());
  tracker.add_stream(ct::Start::vertices(file.frames[0].vertices), frames_[0]);
  const ct::FrameResult& start = tracker.latest(0);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(start.pose[k], file.frames[0].pose[k], 0.5f) << "angle " << k;
  for (int k = 3; k < 6; ++k) EXPECT_NEAR(start.pose[k], file.frames[0].pose[k], 0.02f * file.frames[0].pose[5]);
}

TEST_F(Api, MisuseFailsWithAClearError) {
  EXPECT_NE(error_of([] { ct::Model("no/such/candide3.wfm"); }).find("does not exist"), std::string::npos);
  EXPECT_NE(error_of([] { ct::track_video("no/such/video.mp4", ct::Start::automatic(), model()); }).find("does not exist"),
            std::string::npos);
  ct::Options metal = cpu();
  metal.backend = "metal";
  EXPECT_NE(error_of([&] { metal.check(); }).find("not available"), std::string::npos);
  EXPECT_NE(error_of([&] { ct::Tracker(model(), metal); }).find("not available"), std::string::npos);
  ct::Options variant = cpu();
  variant.variant = 4;
  EXPECT_NE(error_of([&] { ct::Tracker(model(), variant); }).find("variant"), std::string::npos);
  ct::Options step = cpu();
  step.step = 0.0f;
  EXPECT_NE(error_of([&] { step.check(); }).find("step must be in (0, 1]"), std::string::npos);

  ct::Tracker tracker(model(), cpu());
  EXPECT_NE(error_of([&] { tracker.add_stream(ct::Start::init_json("{ not json"), frames_[0]); }).find("not valid JSON"),
            std::string::npos);
  EXPECT_NE(error_of([&] { tracker.add_stream(ct::Start::init_json(R"({"pose": {"tx": 40, "tz": 5}})"), frames_[0]); })
                .find("outside the frame"),
            std::string::npos);
  EXPECT_NE(error_of([&] { tracker.add_stream(ct::Start::landmarks68({{1, 2}, {3, 4}}), frames_[0]); }).find("68 points"),
            std::string::npos);
  EXPECT_NE(error_of([&] { tracker.add_stream(ct::Start::init_file(init()), cv::Mat()); }).find("empty"),
            std::string::npos);
  const std::uint8_t pixels[4] = {};
  EXPECT_NE(error_of([&] { tracker.add_stream(ct::Start::init_file(init()), ct::GreyImage{pixels, 4, 1, 2}); })
                .find("stride 2 is less than the width 4"),
            std::string::npos);
  EXPECT_NE(error_of([&] { tracker.track(frames_[1]); }).find("1 frames given for 0 streams"), std::string::npos);
  EXPECT_NE(error_of([&] { (void)tracker.latest(0); }).find("no stream 0"), std::string::npos);

  tracker.add_stream(ct::Start::init_file(init()), frames_[0]);
  cv::Mat small;
  cv::resize(frames_[1], small, {frames_[1].cols / 2, frames_[1].rows / 2});
  const std::string size_error = error_of([&] { tracker.track(small); });
  EXPECT_NE(size_error.find("stream started on " + std::to_string(frames_[0].cols)), std::string::npos) << size_error;
  cv::Mat wide_type;
  frames_[1].convertTo(wide_type, CV_32F);
  EXPECT_NE(error_of([&] { tracker.track(wide_type); }).find("8- or 16-bit"), std::string::npos);
  // A refused frame leaves the stream as it was: the next good frame tracks on.
  EXPECT_EQ(tracker.track(frames_[1]).frame, 1);
}

}  // namespace
