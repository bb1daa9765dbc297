#include "io/frame_source.h"

#include "io/source_openers.h"

#include <opencv2/imgproc.hpp>

#include <filesystem>
#include <regex>
#include <stdexcept>

namespace face {

void FrameSource::accept(const cv::Mat& bgr) {
  if (frames_read_ == 0) size_ = bgr.size();
  else if (bgr.size() != size_)
    throw std::runtime_error(name_ + ": frame " + std::to_string(frames_read_) + " is " + std::to_string(bgr.cols) +
                             "x" + std::to_string(bgr.rows) + ", earlier frames were " + std::to_string(size_.width) +
                             "x" + std::to_string(size_.height));
  ++frames_read_;
}

namespace sources {

void make_bgr(cv::Mat& frame, const std::string& what) {
  if (frame.depth() == CV_16U) frame.convertTo(frame, CV_8U, 1.0 / 257.0);
  else if (frame.depth() != CV_8U) throw std::runtime_error(what + " is not 8- or 16-bit");
  if (frame.channels() == 1) cv::cvtColor(frame, frame, cv::COLOR_GRAY2BGR);
  else if (frame.channels() == 4) cv::cvtColor(frame, frame, cv::COLOR_BGRA2BGR);
}

}  // namespace sources

SourceKind source_kind_of(const std::string& spec) {
  static const std::regex camera(R"(^(camera:[0-9]+|/dev/video[0-9]+)$)");
  static const std::regex network(R"(^(rtsp|rtsps|rtmp|http|https|tcp|udp|srt)://.+)", std::regex::icase);
  // A printf-style integer conversion: %d, %06d, %3d...
  static const std::regex pattern(R"(%0?[0-9]*d)");
  if (std::regex_match(spec, camera)) return SourceKind::kCamera;
  if (std::regex_match(spec, network)) return SourceKind::kNetwork;
  if (std::filesystem::is_directory(spec) || std::regex_search(spec, pattern)) return SourceKind::kImages;
  return SourceKind::kFile;
}

std::unique_ptr<FrameSource> open_frame_source(const std::string& spec, const SourceOptions& options) {
  if (spec.empty()) throw std::runtime_error("an empty name is not a video, camera, stream or image folder");
  switch (const SourceKind kind = source_kind_of(spec)) {
    case SourceKind::kFile: return sources::open_video_file(spec);
    case SourceKind::kImages: return sources::open_images(spec, options);
    case SourceKind::kCamera:
    case SourceKind::kNetwork: return sources::open_capture(spec, kind, options);
  }
  throw std::logic_error("unhandled source kind");
}

}  // namespace face
