// Bad and unusual videos, read by face::VideoReader and tracked by cca-track:
// a file cut in half, a video with no frame, frames that change size, colour
// frames and 16-bit grey frames. What each gets is listed in RELIABILITY.md.
#include "../src/test_data.h"
#include "io/track_csv.h"
#include "io/video.h"
#include "tool_runner.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <vector>

namespace face {
namespace {

using testing::ToolRun;

class VideoInput : public testing::ToolTest {
 protected:
  // A short synthetic sequence in seq/ (video.mp4 for h264, video.avi for mjpeg).
  void make_sequence(int frames, const std::string& codec) const {
    ToolTest::make_sequence(CCA_SYNTH_EXE, testing::model_path(), frames, "--seed 3 --codec " + codec);
  }
  ToolRun track(const std::string& video, const std::string& out) const {
    return run(CCA_TRACK_EXE, "--model '" + testing::model_path() + "' '" + video + "' --init '" +
                                  path("seq/init.json") + "' --out '" + out + "' --backend cpu");
  }
  // The first `bytes` bytes of `from`, as `to`.
  static void cut(const std::string& from, const std::string& to, std::uintmax_t bytes) {
    std::ifstream in(from, std::ios::binary);
    std::vector<char> data(bytes);
    in.read(data.data(), static_cast<std::streamsize>(bytes));
    std::ofstream(to, std::ios::binary).write(data.data(), in.gcount());
  }
  // Exactly one error line, last, naming `what`.
  static void expect_one_error_line(const ToolRun& r, const std::string& what) {
    EXPECT_NE(r.status, 0) << r.err;
    const std::vector<std::string> lines = testing::lines_of(r.err);
    ASSERT_FALSE(lines.empty());
    EXPECT_EQ(r.err.find("error:"), r.err.rfind("error:")) << "one error line:\n" << r.err;
    EXPECT_EQ(lines.back().rfind("cca-track: error: ", 0), 0u) << r.err;
    EXPECT_NE(lines.back().find(what), std::string::npos) << r.err;
  }
  static int frames_in(const std::string& video) {
    VideoReader reader(video);
    cv::Mat frame;
    while (reader.read(frame)) {
    }
    return reader.frames_read();
  }
};

TEST_F(VideoInput, AnAviCutInHalfKeepsTheFramesBeforeTheCut) {
  make_sequence(16, "mjpeg");
  const std::string whole = path("seq/video.avi"), half = path("half.avi");
  cut(whole, half, std::filesystem::file_size(whole) / 2);

  VideoReader complete(whole);
  cv::Mat frame;
  while (complete.read(frame)) {
  }
  EXPECT_EQ(complete.frames_read(), 16);
  EXPECT_FALSE(complete.ended_early());
  EXPECT_EQ(complete.early_end_message(), "");

  VideoReader cut_reader(half);
  EXPECT_EQ(cut_reader.frame_count_hint(), 16) << "the AVI header still announces every frame";
  while (cut_reader.read(frame)) {
  }
  const int kept = cut_reader.frames_read();
  EXPECT_GE(kept, 6);
  EXPECT_LE(kept, 9);
  EXPECT_TRUE(cut_reader.ended_early());
  EXPECT_NE(cut_reader.early_end_message().find("half.avi' ended after " + std::to_string(kept) + " of the 16"),
            std::string::npos)
      << cut_reader.early_end_message();
  EXPECT_FALSE(cut_reader.read(frame)) << "stays ended";

  // cca-track writes a row for every frame that could be decoded, and says
  // that the video ended early with exit status 2.
  const ToolRun r = track(half, path("half.csv"));
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("error: video '" + half + "' ended after " + std::to_string(kept) + " of the 16"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("the " + std::to_string(kept) + " frames before it are in " + path("half.csv")),
            std::string::npos)
      << r.err;
  ASSERT_TRUE(std::filesystem::exists(path("half.csv"))) << r.err;
  const std::vector<TrackRow> rows = read_track_csv(path("half.csv"));
  ASSERT_EQ(static_cast<int>(rows.size()), kept) << r.err;
  for (int i = 0; i < kept; ++i) EXPECT_EQ(rows[i].frame, i);
}

TEST_F(VideoInput, AnMp4CutInHalfIsRejectedClearly) {
  make_sequence(8, "h264");
  const std::string whole = path("seq/video.mp4"), half = path("half.mp4");
  cut(whole, half, std::filesystem::file_size(whole) / 2);  // the index (moov) is at the end: gone
  const int before = file_count();
  const ToolRun r = track(half, path("t.csv"));
  expect_one_error_line(r, "cannot open '" + half + "' as a video");
  EXPECT_EQ(file_count(), before);
}

TEST_F(VideoInput, AVideoWithoutFramesIsRejectedClearly) {
  make_sequence(1, "h264");
  const std::string empty = path("empty.avi");
  {
    cv::VideoWriter writer(empty, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 25.0, {64, 48});
    ASSERT_TRUE(writer.isOpened());
  }
  ASSERT_TRUE(std::filesystem::exists(empty));
  EXPECT_THROW(VideoReader{empty}, std::runtime_error);
  const int before = file_count();
  const ToolRun r = track(empty, path("t.csv"));
  expect_one_error_line(r, "'" + empty + "'");
  EXPECT_TRUE(r.err.find("no readable frame") != std::string::npos || r.err.find("as a video") != std::string::npos)
      << r.err;
  EXPECT_EQ(file_count(), before);
}

// Concatenated JPEGs (FFmpeg's raw MJPEG stream) may change size at any
// frame. OpenCV's FFmpeg reader (4.6) scales every decoded frame to the
// first frame's size, so the change never reaches VideoReader's size check:
// the smaller frame is tracked stretched. This pins that down; a reader that
// passed the change through would get VideoReader's error instead.
TEST_F(VideoInput, AFrameThatChangesSizeIsScaledToTheFirstSize) {
  make_sequence(6, "mjpeg");
  const std::string mixed = path("mixed.mjpeg");
  cv::Size first;
  {
    cv::VideoCapture source(path("seq/video.avi"), cv::CAP_FFMPEG);
    std::ofstream out(mixed, std::ios::binary);
    cv::Mat frame;
    std::vector<std::uint8_t> jpeg;
    for (int i = 0; i < 5 && source.read(frame); ++i) {
      first = frame.size();
      if (i == 4) cv::resize(frame, frame, {}, 0.5, 0.5);
      cv::imencode(".jpg", frame, jpeg);
      out.write(reinterpret_cast<const char*>(jpeg.data()), static_cast<std::streamsize>(jpeg.size()));
    }
  }
  VideoReader reader(mixed);
  EXPECT_EQ(reader.size(), first);
  cv::Mat frame;
  int frames = 0;
  while (reader.read(frame)) {
    EXPECT_EQ(frame.size(), first) << "frame " << frames;
    ++frames;
  }
  EXPECT_EQ(frames, 5);
}

// Colour frames come out of the reader as BGR and are tracked as their luma.
TEST_F(VideoInput, ColourFramesBecomeTheirLuma) {
  const std::string video = path("colour.avi");
  const cv::Scalar colours[] = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {40, 120, 200}};  // B, G, R
  {
    cv::VideoWriter writer(video, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 25.0, {128, 32});
    ASSERT_TRUE(writer.isOpened());
    cv::Mat frame(32, 128, CV_8UC3);
    for (int i = 0; i < 4; ++i) frame(cv::Rect(32 * i, 0, 32, 32)).setTo(colours[i]);
    for (int f = 0; f < 3; ++f) writer.write(frame);
  }
  VideoReader reader(video);
  cv::Mat frame;
  ASSERT_TRUE(reader.read(frame));
  ASSERT_EQ(frame.type(), CV_8UC3);
  const cv::Mat grey = to_grey(frame);
  ASSERT_EQ(grey.type(), CV_8UC1);
  for (int i = 0; i < 4; ++i) {
    const cv::Scalar& c = colours[i];
    const double luma = 0.114 * c[0] + 0.587 * c[1] + 0.299 * c[2];
    EXPECT_NEAR(grey.at<std::uint8_t>(16, 32 * i + 16), luma, 6.0) << "patch " << i;
  }
}

// 16-bit grey (FFV1 gray16le, as a lab camera might record) is scaled to 8
// bits by the decoder: value v·257 reads as v.
TEST_F(VideoInput, SixteenBitGreyIsScaledToEightBits) {
  if (std::system("ffmpeg -version >/dev/null 2>&1") != 0) GTEST_SKIP() << "needs the ffmpeg command";
  const int width = 64, height = 16;
  std::vector<std::uint16_t> pixels(static_cast<std::size_t>(width * height));
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) pixels[static_cast<std::size_t>(y * width + x)] = x < 32 ? 40 * 257 : 200 * 257;
  {
    std::ofstream raw(path("grey16.raw"), std::ios::binary);
    for (int f = 0; f < 3; ++f)
      raw.write(reinterpret_cast<const char*>(pixels.data()), static_cast<std::streamsize>(pixels.size() * 2));
  }
  const std::string video = path("grey16.mkv");
  const std::string command = "ffmpeg -v error -y -f rawvideo -pix_fmt gray16le -s 64x16 -r 25 -i '" +
                              path("grey16.raw") + "' -c:v ffv1 -pix_fmt gray16le '" + video + "'";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  VideoReader reader(video);
  cv::Mat frame;
  ASSERT_TRUE(reader.read(frame));
  const cv::Mat grey = to_grey(frame);
  ASSERT_EQ(grey.type(), CV_8UC1);
  EXPECT_NEAR(grey.at<std::uint8_t>(8, 8), 40, 1);
  EXPECT_NEAR(grey.at<std::uint8_t>(8, 50), 200, 1);
  EXPECT_EQ(frames_in(video), 3);
}

// to_grey itself takes 16-bit frames (e.g. decoded with CAP_PROP_CONVERT_RGB off) and rejects float ones.
TEST_F(VideoInput, ToGreyScalesSixteenBitAndRejectsOtherDepths) {
  const cv::Mat sixteen(2, 2, CV_16UC1, cv::Scalar(100 * 257));
  const cv::Mat grey = to_grey(sixteen);
  ASSERT_EQ(grey.type(), CV_8UC1);
  EXPECT_EQ(grey.at<std::uint8_t>(1, 1), 100);
  EXPECT_EQ(to_grey(cv::Mat(2, 2, CV_16UC3, cv::Scalar(0, 0, 255 * 257))).at<std::uint8_t>(0, 0), 76);
  EXPECT_THROW(to_grey(cv::Mat(2, 2, CV_32FC1, cv::Scalar(0.5))), std::runtime_error);
}

}  // namespace
}  // namespace face
