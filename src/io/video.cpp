#include "io/video.h"

#include "io/atomic_file.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <system_error>

namespace face {

namespace {

// FFmpeg prints its own complaints (e.g. "moov atom not found") on standard
// error; ours already say what failed, so theirs are silenced unless the user
// asks for them through OpenCV's variable.
void quiet_ffmpeg() { ::setenv("OPENCV_FFMPEG_LOGLEVEL", "-8", /*overwrite=*/0); }

}  // namespace

VideoReader::VideoReader(const std::filesystem::path& path) : path_(path) {
  quiet_ffmpeg();
  if (!std::filesystem::is_regular_file(path)) throw std::runtime_error("video '" + path.string() + "' does not exist");
  if (!capture_.open(path.string(), cv::CAP_FFMPEG) || !capture_.isOpened())
    throw std::runtime_error("cannot open '" + path.string() + "' as a video");
  if (!capture_.read(first_) || first_.empty())
    throw std::runtime_error("video '" + path.string() + "' has no readable frame");
  size_ = first_.size();
  const double fps = capture_.get(cv::CAP_PROP_FPS);
  if (fps > 0.0 && fps < 1000.0) fps_ = fps;
  const double count = capture_.get(cv::CAP_PROP_FRAME_COUNT);
  if (count > 0.0) frame_count_hint_ = static_cast<int>(count);
}

bool VideoReader::read(cv::Mat& bgr) {
  if (!first_.empty()) {
    bgr = first_;
    first_.release();
  } else if (ended_ || !capture_.read(bgr) || bgr.empty()) {
    ended_ = true;
    return false;
  }
  if (bgr.size() != size_)
    throw std::runtime_error("video '" + path_.string() + "': frame " + std::to_string(frames_read_) + " is " +
                             std::to_string(bgr.cols) + "x" + std::to_string(bgr.rows) + ", earlier frames were " +
                             std::to_string(size_.width) + "x" + std::to_string(size_.height));
  ++frames_read_;
  return true;
}

bool VideoReader::ended_early() const {
  if (!ended_ || frame_count_hint_ <= 0) return false;
  const int tolerance = std::max(1, frame_count_hint_ / 50);
  return frames_read_ < frame_count_hint_ - tolerance;
}

std::string VideoReader::early_end_message() const {
  if (!ended_early()) return "";
  return "video '" + path_.string() + "' ended after " + std::to_string(frames_read_) + " of the " +
         std::to_string(frame_count_hint_) + " frames its header announces (truncated or damaged)";
}

cv::Mat to_grey(const cv::Mat& frame) {
  cv::Mat eight_bit = frame;
  if (frame.depth() == CV_16U) frame.convertTo(eight_bit, CV_8U, 1.0 / 257.0);
  else if (frame.depth() != CV_8U) throw std::runtime_error("unsupported frame pixel type");
  if (eight_bit.channels() == 1) return eight_bit;
  cv::Mat grey;
  cv::cvtColor(eight_bit, grey, eight_bit.channels() == 4 ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGR2GRAY);
  return grey;
}

void to_grey(const cv::Mat& frame, cv::Mat& out) {
  cv::Mat eight_bit = frame;
  if (frame.depth() == CV_16U) frame.convertTo(eight_bit, CV_8U, 1.0 / 257.0);
  else if (frame.depth() != CV_8U) throw std::runtime_error("unsupported frame pixel type");
  if (eight_bit.channels() == 1) eight_bit.copyTo(out);
  else cv::cvtColor(eight_bit, out, eight_bit.channels() == 4 ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGR2GRAY);
}

AtomicVideoWriter::AtomicVideoWriter(std::filesystem::path target, double fps, cv::Size size, VideoCodec codec)
    : target_(std::move(target)), temporary_(temporary_path_for(target_)), size_(size) {
  quiet_ffmpeg();
  const int fourcc = codec == VideoCodec::kH264 ? cv::VideoWriter::fourcc('a', 'v', 'c', '1')
                                                 : cv::VideoWriter::fourcc('M', 'J', 'P', 'G');
  if (!writer_.open(temporary_.string(), cv::CAP_FFMPEG, fourcc, fps, size, true) || !writer_.isOpened())
    throw std::runtime_error("cannot write video '" + target_.string() + "' (" +
                             (codec == VideoCodec::kH264 ? "H.264" : "MJPEG") +
                             " encoder unavailable, or the folder is not writable)");
}

AtomicVideoWriter::~AtomicVideoWriter() {
  if (committed_) return;
  writer_.release();
  std::error_code ignored;  // best effort while unwinding from an error
  std::filesystem::remove(temporary_, ignored);
}

void AtomicVideoWriter::write(const cv::Mat& bgr) {
  if (bgr.size() != size_ || bgr.type() != CV_8UC3)
    throw std::runtime_error("video '" + target_.string() + "': frame must be " + std::to_string(size_.width) + "x" +
                             std::to_string(size_.height) + " BGR");
  writer_.write(bgr);
}

void AtomicVideoWriter::commit() {
  writer_.release();
  if (!std::filesystem::is_regular_file(temporary_) || std::filesystem::file_size(temporary_) == 0)
    throw std::runtime_error("writing video '" + target_.string() + "' failed");
  commit_temporary(temporary_, target_);
  committed_ = true;
}

}  // namespace face
