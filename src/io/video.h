#pragma once
// Video in and out through OpenCV (FFmpeg). Frames are handed out as 8-bit grey
// for tracking and kept in colour for overlays.

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include <filesystem>
#include <string>

namespace face {

class VideoReader {
 public:
  // Throws std::runtime_error when the file is missing or not a readable video.
  explicit VideoReader(const std::filesystem::path& path);
  // Next frame as BGR; false at the end. Throws if a frame changes size.
  bool read(cv::Mat& bgr);
  double fps() const { return fps_; }
  cv::Size size() const { return size_; }
  int frames_read() const { return frames_read_; }
  // The container's frame count (may be an estimate, -1 if unknown).
  int frame_count_hint() const { return frame_count_hint_; }
  // After read() returned false: true when the video ended clearly short of
  // the frame count its container announces (more than 1 frame or 2% short),
  // i.e. the file is truncated or damaged. FFmpeg reports a broken stream as
  // an ordinary end, so this is the only sign of it. A file cut within its
  // last 2% is not detected.
  bool ended_early() const;
  // "video 'v.avi' ended after 10 of the 20 frames its header announces
  // (truncated or damaged)"; empty unless ended_early().
  std::string early_end_message() const;

 private:
  std::filesystem::path path_;
  cv::VideoCapture capture_;
  double fps_ = 25.0;
  cv::Size size_;
  int frames_read_ = 0, frame_count_hint_ = -1;
  bool ended_ = false;
  cv::Mat first_;  // frame 0, read at open to learn the size
};

cv::Mat to_grey(const cv::Mat& frame);
// The same into `out`, in place when `out` already has the frame's size and
// is 8-bit grey (a tracker's frame buffer): the decoder's output goes
// straight where the tracker reads it.
void to_grey(const cv::Mat& frame, cv::Mat& out);

enum class VideoCodec { kH264, kMjpeg };

// Writes to a temporary file beside the target; commit() renames it into place,
// destruction without commit() removes it.
class AtomicVideoWriter {
 public:
  AtomicVideoWriter(std::filesystem::path target, double fps, cv::Size size, VideoCodec codec);
  ~AtomicVideoWriter();
  AtomicVideoWriter(const AtomicVideoWriter&) = delete;
  AtomicVideoWriter& operator=(const AtomicVideoWriter&) = delete;

  void write(const cv::Mat& bgr);
  void commit();

 private:
  std::filesystem::path target_, temporary_;
  cv::VideoWriter writer_;
  cv::Size size_;
  bool committed_ = false;
};

}  // namespace face
