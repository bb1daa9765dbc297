#include "synth/video_output.h"

#include "io/atomic_file.h"

#include <iostream>
#include <stdexcept>
#include <system_error>

namespace face::synth {

OutputCodec parse_codec(const std::string& name) {
  if (name == "h264") return OutputCodec::kH264;
  if (name == "mjpeg") return OutputCodec::kMjpeg;
  if (name == "none") return OutputCodec::kLossless;
  throw std::invalid_argument("--codec must be h264, mjpeg or none (lossless), not '" + name + "'");
}

VideoOutput::VideoOutput(const std::filesystem::path& stem, double fps, cv::Size size, OutputCodec codec)
    : codec_(codec) {
  if (codec == OutputCodec::kH264) {
    path_ = stem.string() + ".mp4";
    try {
      lossy_.emplace(path_, fps, size, VideoCodec::kH264);
      return;
    } catch (const std::runtime_error&) {
      std::cerr << "cca-synth: warning: this OpenCV/FFmpeg cannot encode H.264; writing MJPEG instead\n";
      codec_ = OutputCodec::kMjpeg;
    }
  }
  path_ = stem.string() + ".avi";
  if (codec_ == OutputCodec::kMjpeg) {
    lossy_.emplace(path_, fps, size, VideoCodec::kMjpeg);
    return;
  }
  temporary_ = temporary_path_for(path_);
  if (!lossless_.open(temporary_.string(), cv::CAP_FFMPEG, cv::VideoWriter::fourcc('F', 'F', 'V', '1'), fps, size,
                      true))
    throw std::runtime_error("cannot write video '" + path_.string() +
                             "' (FFV1 encoder unavailable, or the folder is not writable)");
}

VideoOutput::~VideoOutput() {
  if (committed_ || lossy_) return;  // AtomicVideoWriter cleans up after itself
  lossless_.release();
  std::error_code ignored;  // best effort while unwinding from an error
  std::filesystem::remove(temporary_, ignored);
}

void VideoOutput::write(const cv::Mat& bgr) {
  if (lossy_)
    lossy_->write(bgr);
  else
    lossless_.write(bgr);
}

void VideoOutput::commit() {
  if (lossy_) {
    lossy_->commit();
  } else {
    lossless_.release();
    if (!std::filesystem::is_regular_file(temporary_) || std::filesystem::file_size(temporary_) == 0)
      throw std::runtime_error("writing video '" + path_.string() + "' failed");
    commit_temporary(temporary_, path_);
  }
  committed_ = true;
}

}  // namespace face::synth
