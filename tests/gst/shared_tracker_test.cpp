// ccatrack's shared tracker against a Tracker of its own per stream: sources
// fed from their own threads in step get exactly the numbers they get alone;
// a source that sends nothing holds the others up only until the deadline,
// and costs them nothing in accuracy (it sits out of those batches, and its
// own frames, sent later, are tracked as they would be alone); equal
// settings share one tracker, others do not.
#include "shared_tracker.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <thread>
#include <unistd.h>

namespace ccagst {
namespace {

namespace ct = cca_tracker;
using namespace std::chrono_literals;

constexpr int kFrames = 6;

class SharedTrackerTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = std::filesystem::temp_directory_path() / ("ccatrack_shared_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    const std::string command = std::string("'") + CCA_SYNTH_EXE + "' --out '" + dir_.string() + "' --frames " +
                                std::to_string(kFrames) + " --seed 13 --width 240 --height 192 --face-px 80 >/dev/null 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
    cv::VideoCapture video((dir_ / "video.mp4").string());
    for (cv::Mat frame, grey; video.read(frame);) {
      cv::cvtColor(frame, grey, cv::COLOR_BGR2GRAY);
      greys_.push_back(grey.clone());
    }
    ASSERT_EQ(static_cast<int>(greys_.size()), kFrames);
    ct::Options cpu;
    cpu.backend = "cpu";
    ct::Tracker alone(ct::Model(), cpu);
    alone.add_stream(start(), greys_[0]);
    alone_.push_back(alone.latest(0));
    for (int f = 1; f < kFrames; ++f) alone_.push_back(alone.track(greys_[f]));
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(dir_); }

  static ct::Start start() { return ct::Start::init_file((dir_ / "init.json").string()); }
  static ct::GreyImage image(int f) {
    const cv::Mat& m = greys_[static_cast<size_t>(f)];
    return {m.data, m.cols, m.rows, static_cast<std::ptrdiff_t>(m.step)};
  }
  static void expect_alone(const ct::SourceRows& rows, int f) {
    EXPECT_EQ(rows.frame, f);
    ASSERT_EQ(rows.faces.size(), 1u) << "frame " << f;
    expect_alone(rows.faces.front(), f);
  }
  static void expect_alone(const ct::FrameResult& got, int f) {
    const ct::FrameResult& want = alone_[static_cast<size_t>(f)];
    EXPECT_EQ(got.success, want.success) << "frame " << f;
    EXPECT_EQ(got.pose, want.pose) << "frame " << f;
    EXPECT_EQ(got.animation, want.animation) << "frame " << f;
    ASSERT_EQ(got.vertices.size(), want.vertices.size());
    for (size_t v = 0; v < got.vertices.size(); ++v) EXPECT_EQ(got.vertices[v].x, want.vertices[v].x) << f << " " << v;
  }

  static inline std::filesystem::path dir_;
  static inline std::vector<cv::Mat> greys_;
  static inline std::vector<ct::FrameResult> alone_;
};

TEST_F(SharedTrackerTest, StreamsInStepGetTheirNumbersAlone) {
  SharedTracker shared({"", "cpu", ""});
  ct::SourceRows first;
  const int a = shared.start(start(), image(0), {}, first);
  const int b = shared.start(start(), image(0), {}, first);
  EXPECT_EQ(first.source, b);
  expect_alone(first, 0);
  std::vector<ct::SourceRows> from_b;
  std::thread other([&] {
    for (int f = 1; f < kFrames; ++f) from_b.push_back(shared.track(b, image(f), f / 25.0, 60s));
  });
  for (int f = 1; f < kFrames; ++f) expect_alone(shared.track(a, image(f), f / 25.0, 60s), f);
  other.join();
  for (int f = 1; f < kFrames; ++f) expect_alone(from_b[static_cast<size_t>(f - 1)], f);
}

TEST_F(SharedTrackerTest, ASilentStreamIsWaitedForOnlyUntilTheDeadline) {
  SharedTracker shared({"", "cpu", ""});
  ct::SourceRows first;
  const int a = shared.start(start(), image(0), {}, first);
  const int late = shared.start(start(), image(0), {}, first);  // live, but sends no frame for a while
  for (int f = 1; f < kFrames; ++f) {
    const auto before = std::chrono::steady_clock::now();
    expect_alone(shared.track(a, image(f), f / 25.0, 30ms), f);
    EXPECT_GE(std::chrono::steady_clock::now() - before, 30ms) << "frame " << f << " did not wait for the other stream";
  }
  // Its frames, late, are its own frames 1.. (it sat those batches out, it was not re-tracked).
  shared.leave(a);
  for (int f = 1; f < kFrames; ++f) expect_alone(shared.track(late, image(f), f / 25.0, 30ms), f);
}

TEST_F(SharedTrackerTest, AStreamThatLeftIsNotWaitedFor) {
  SharedTracker shared({"", "cpu", ""});
  ct::SourceRows first;
  const int a = shared.start(start(), image(0), {}, first);
  const int b = shared.start(start(), image(0), {}, first);
  shared.leave(b);
  for (int f = 1; f < kFrames; ++f) expect_alone(shared.track(a, image(f), f / 25.0, 600s), f);  // would hang otherwise
}

TEST_F(SharedTrackerTest, EqualSettingsShareOneTracker) {
  const auto one = SharedTracker::get({"", "cpu", ""});
  EXPECT_EQ(SharedTracker::get({"", "cpu", ""}), one);
  EXPECT_NE(SharedTracker::get({"", "cpu", "other"}), one);
}

}  // namespace
}  // namespace ccagst
