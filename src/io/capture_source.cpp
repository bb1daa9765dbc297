// Cameras (V4L2) and network streams (FFmpeg): sources with no end known in
// advance. A network stream's timestamps are its own (the container's
// presentation times); a camera's are the time since its first frame.
#include "io/source_openers.h"

#include <opencv2/videoio.hpp>

#include <chrono>
#include <cstdlib>
#include <stdexcept>

namespace face::sources {
namespace {

class CaptureSource final : public FrameSource {
 public:
  CaptureSource(const std::string& spec, SourceKind kind, const SourceOptions& options) : FrameSource(spec, kind) {
    // FFmpeg's own complaints stay quiet: ours say what failed.
    ::setenv("OPENCV_FFMPEG_LOGLEVEL", "-8", /*overwrite=*/0);
    bool opened = false;
    if (kind == SourceKind::kCamera) {
      const std::size_t digits = spec.find_first_of("0123456789");
      opened = capture_.open(std::atoi(spec.c_str() + digits), cv::CAP_V4L2);
    } else {
      opened = capture_.open(spec, cv::CAP_FFMPEG,
                             {cv::CAP_PROP_OPEN_TIMEOUT_MSEC, options.network_timeout_ms,
                              cv::CAP_PROP_READ_TIMEOUT_MSEC, options.network_timeout_ms});
    }
    if (!opened || !capture_.isOpened())
      throw std::runtime_error(kind == SourceKind::kCamera ? "cannot open camera '" + spec + "' (no such device, or busy)"
                                                           : "cannot open network stream '" + spec + "' (no answer within " +
                                                                 std::to_string(options.network_timeout_ms / 1000) + " s, or not a video)");
    if (!capture_.read(first_) || first_.empty()) throw std::runtime_error("'" + spec + "' gave no frame");
    make_bgr(first_, "'" + spec + "'");
    size_ = first_.size();
    const double fps = capture_.get(cv::CAP_PROP_FPS);
    if (fps > 0.0 && fps < 1000.0) fps_ = fps;
  }

  bool read(SourceFrame& frame) override {
    if (!first_.empty()) {
      frame.bgr = std::move(first_);
      first_.release();
    } else if (!capture_.read(frame.bgr) || frame.bgr.empty()) {
      return false;
    } else {
      make_bgr(frame.bgr, "'" + name() + "'");
    }
    frame.timestamp_s = timestamp();
    accept(frame.bgr);
    return true;
  }

 private:
  // The stream's own clock while it has one that does not run backwards,
  // else the time since the first frame.
  double timestamp() {
    const auto now = std::chrono::steady_clock::now();
    if (frames_read_ == 0) start_ = now;
    if (own_clock_) {
      const double ms = capture_.get(cv::CAP_PROP_POS_MSEC);
      if (frames_read_ == 0) first_ms_ = ms;
      own_clock_ = ms >= 0.0 && ms >= last_ms_;
      last_ms_ = ms;
      if (own_clock_) return (ms - first_ms_) / 1000.0;
    }
    return std::chrono::duration<double>(now - start_).count();
  }

  cv::VideoCapture capture_;
  cv::Mat first_;
  std::chrono::steady_clock::time_point start_;
  bool own_clock_ = kind() == SourceKind::kNetwork;
  double first_ms_ = 0.0, last_ms_ = 0.0;
};

}  // namespace

std::unique_ptr<FrameSource> open_capture(const std::string& spec, SourceKind kind, const SourceOptions& options) {
  return std::make_unique<CaptureSource>(spec, kind, options);
}

}  // namespace face::sources
