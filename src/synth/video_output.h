#pragma once
// The synthetic video file: H.264 (.mp4) or MJPEG (.avi) through io/video's
// AtomicVideoWriter, or lossless FFV1 (.avi) for exact pixels. Written whole or
// not at all. If this OpenCV/FFmpeg build cannot encode H.264 it says so on
// standard error and writes MJPEG instead.

#include "io/video.h"

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include <filesystem>
#include <optional>
#include <string>

namespace face::synth {

enum class OutputCodec { kH264, kMjpeg, kLossless };

// "h264", "mjpeg" or "none" (lossless); throws std::invalid_argument otherwise.
OutputCodec parse_codec(const std::string& name);

class VideoOutput {
 public:
  // Writes `stem` + the codec's extension (stem "out/video" → "out/video.mp4").
  VideoOutput(const std::filesystem::path& stem, double fps, cv::Size size, OutputCodec codec);
  ~VideoOutput();
  VideoOutput(const VideoOutput&) = delete;
  VideoOutput& operator=(const VideoOutput&) = delete;

  void write(const cv::Mat& bgr);
  void commit();
  const std::filesystem::path& path() const { return path_; }
  OutputCodec codec() const { return codec_; }

 private:
  std::filesystem::path path_, temporary_;
  OutputCodec codec_;
  std::optional<AtomicVideoWriter> lossy_;
  cv::VideoWriter lossless_;  // FFV1: io/video has no lossless codec (yet)
  bool committed_ = false;
};

}  // namespace face::synth
