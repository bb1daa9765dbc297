// Frame sources and decoding ahead: image folders and file patterns read in
// order with their timestamps, names classified into kinds, bad names
// refused with a reason, and DecodeAhead giving every frame of a source in
// order (or, for a live one that outruns its consumer, marking the frames it
// dropped) and passing on the error that stopped a source.
#include "io/decode_ahead.h"
#include "io/frame_source.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace face {
namespace {

namespace fs = std::filesystem;

class FrameSources : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("cca-frame-source-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  // A 32×24 grey image whose every pixel is `value`.
  void write_image(const fs::path& path, int value) const {
    ASSERT_TRUE(cv::imwrite(path.string(), cv::Mat(24, 32, CV_8U, cv::Scalar(value))));
  }
  fs::path dir_;
};

TEST_F(FrameSources, NamesAreClassifiedByWhatTheyName) {
  EXPECT_EQ(source_kind_of("camera:0"), SourceKind::kCamera);
  EXPECT_EQ(source_kind_of("/dev/video2"), SourceKind::kCamera);
  EXPECT_EQ(source_kind_of("rtsp://cam.local/stream"), SourceKind::kNetwork);
  EXPECT_EQ(source_kind_of("TCP://127.0.0.1:5000"), SourceKind::kNetwork);
  EXPECT_EQ(source_kind_of("udp://@:1234"), SourceKind::kNetwork);
  EXPECT_EQ(source_kind_of("frames/%06d.png"), SourceKind::kImages);
  EXPECT_EQ(source_kind_of(dir_.string()), SourceKind::kImages);
  EXPECT_EQ(source_kind_of("talk.mp4"), SourceKind::kFile);
  EXPECT_EQ(source_kind_of("camera:x"), SourceKind::kFile);
}

TEST_F(FrameSources, AFolderIsReadInNameOrderAtItsFrameRate) {
  for (int i : {2, 0, 1}) write_image(dir_ / ("f" + std::to_string(i) + ".png"), 10 * i + 5);
  std::ofstream(dir_ / "notes.txt") << "not an image";
  const auto source = open_frame_source(dir_.string(), SourceOptions{.images_fps = 10.0});
  EXPECT_EQ(source->kind(), SourceKind::kImages);
  EXPECT_FALSE(source->live());
  EXPECT_EQ(source->size(), cv::Size(32, 24));
  EXPECT_EQ(source->frame_count_hint(), 3);
  SourceFrame frame;
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(source->read(frame)) << i;
    EXPECT_EQ(frame.bgr.type(), CV_8UC3);
    EXPECT_EQ(frame.bgr.at<cv::Vec3b>(3, 4), cv::Vec3b::all(static_cast<uchar>(10 * i + 5))) << i;
    EXPECT_DOUBLE_EQ(frame.timestamp_s, i / 10.0);
  }
  EXPECT_FALSE(source->read(frame));
  EXPECT_TRUE(source->early_end().empty());
}

TEST_F(FrameSources, APatternCountsUpFromItsFirstFileUntilOneIsMissing) {
  for (int i : {1, 2, 3, 5}) write_image(dir_ / cv::format("%03d.png", i), i);
  const auto source = open_frame_source((dir_ / "%03d.png").string());
  SourceFrame frame;
  for (int i = 1; i <= 3; ++i) {
    ASSERT_TRUE(source->read(frame)) << i;
    EXPECT_EQ(frame.bgr.at<cv::Vec3b>(0, 0)[0], i);
  }
  EXPECT_FALSE(source->read(frame)) << "004.png is missing, so 005.png is not part of the sequence";
}

TEST_F(FrameSources, BadNamesAreRefusedWithAReason) {
  auto message_of = [](const std::string& spec) {
    try {
      open_frame_source(spec);
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("(opened)");
  };
  EXPECT_NE(message_of(dir_.string()).find("has no image"), std::string::npos);
  EXPECT_NE(message_of((dir_ / "%d_%d.png").string()).find("more than one %"), std::string::npos);
  EXPECT_NE(message_of((dir_ / "%04d.png").string()).find("no file matches"), std::string::npos);
  EXPECT_NE(message_of((dir_ / "none.mp4").string()).find("does not exist"), std::string::npos);
  EXPECT_NE(message_of("/dev/video97").find("cannot open camera '/dev/video97'"), std::string::npos);
  EXPECT_NE(message_of("").find("empty name"), std::string::npos);
}

TEST_F(FrameSources, AFrameOfAnotherSizeStopsTheSourceWithItsName) {
  write_image(dir_ / "a.png", 1);
  ASSERT_TRUE(cv::imwrite((dir_ / "b.png").string(), cv::Mat(10, 10, CV_8U, cv::Scalar(2))));
  const auto source = open_frame_source(dir_.string());
  SourceFrame frame;
  ASSERT_TRUE(source->read(frame));
  try {
    source->read(frame);
    FAIL() << "a frame of another size was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("frame 1 is 10x10, earlier frames were 32x24"), std::string::npos) << e.what();
  }
}

// A source of `frames` frames of 8×8 whose pixels are the frame's index;
// live or not; throwing instead of giving frame `fail_at`.
class CountingSource final : public FrameSource {
 public:
  CountingSource(int frames, bool live, int fail_at = -1)
      : FrameSource("counting", live ? SourceKind::kCamera : SourceKind::kFile), frames_(frames), fail_at_(fail_at) {}
  bool read(SourceFrame& frame) override {
    if (frames_read_ == fail_at_) throw std::runtime_error("counting: frame " + std::to_string(fail_at_) + " is broken");
    if (frames_read_ == frames_) {
      done = true;
      return false;
    }
    frame.bgr = cv::Mat(8, 8, CV_8UC3, cv::Scalar::all(frames_read_));
    frame.timestamp_s = 0.5 * frames_read_;
    accept(frame.bgr);
    return true;
  }
  std::atomic<bool> done = false;

 private:
  int frames_, fail_at_;
};

TEST(DecodeAhead, GivesEveryFrameOfAFileInOrderAsGrey) {
  DecodeAhead ahead(std::make_unique<CountingSource>(20, false), 3, /*keep_colour=*/true);
  DecodedFrame frame;
  for (int i = 0; i < 20; ++i) {
    ASSERT_TRUE(ahead.next(frame)) << i;
    EXPECT_EQ(frame.index, i);
    EXPECT_FALSE(frame.dropped);
    EXPECT_DOUBLE_EQ(frame.timestamp_s, 0.5 * i);
    ASSERT_EQ(frame.grey.type(), CV_8U);
    EXPECT_EQ(frame.grey.at<uchar>(2, 3), i);
    EXPECT_EQ(frame.bgr.type(), CV_8UC3);
  }
  EXPECT_FALSE(ahead.next(frame));
  EXPECT_EQ(ahead.dropped(), 0);
}

TEST(DecodeAhead, ALiveSourceThatOutrunsItsConsumerDropsTheOldestFramesButFrameZero) {
  auto source = std::make_unique<CountingSource>(10, true);
  const CountingSource& counting = *source;
  DecodeSignal signal;
  DecodeAhead ahead(std::move(source), 3, /*keep_colour=*/false, &signal);
  // Nothing is taken until the camera has given all its frames.
  for (std::uint64_t seen = 0; !ahead.finished(); seen = signal.count()) signal.wait(seen);
  ASSERT_TRUE(counting.done);
  EXPECT_EQ(ahead.dropped(), 7);
  DecodedFrame frame;
  for (int i = 0; i < 10; ++i) {
    ASSERT_EQ(ahead.poll(frame), DecodeAhead::Poll::kReady) << i;
    EXPECT_EQ(frame.index, i);
    EXPECT_DOUBLE_EQ(frame.timestamp_s, 0.5 * i);
    // Frame 0 stays (the start is defined on it); 1 to 7 give way to the newest two.
    const bool dropped = i >= 1 && i <= 7;
    EXPECT_EQ(frame.dropped, dropped) << i;
    EXPECT_EQ(frame.grey.empty(), dropped) << i;
    EXPECT_TRUE(frame.bgr.empty());
  }
  EXPECT_EQ(ahead.poll(frame), DecodeAhead::Poll::kEnded);
}

TEST(DecodeAhead, TheErrorThatStoppedTheSourceComesAfterItsGoodFrames) {
  DecodeAhead ahead(std::make_unique<CountingSource>(10, false, /*fail_at=*/3), 2, false);
  DecodedFrame frame;
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(ahead.next(frame));
  try {
    ahead.next(frame);
    FAIL() << "the broken frame was not reported";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "counting: frame 3 is broken");
  }
  EXPECT_FALSE(ahead.next(frame)) << "after its error the source has ended";
}

TEST(DecodeAhead, StopsPromptlyWhenDestroyedWithAFullQueue) {
  // A file's decoder waits for room; destruction must wake and join it.
  auto ahead = std::make_unique<DecodeAhead>(std::make_unique<CountingSource>(1000, false), 2, false);
  DecodedFrame frame;
  ASSERT_TRUE(ahead->next(frame));
  ahead.reset();
  SUCCEED();
}

}  // namespace
}  // namespace face
