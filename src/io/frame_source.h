#pragma once
// Where a tracker's frames come from: a video file, a camera, a network
// stream, a folder of images or a printf-style file pattern. Every source
// hands out BGR frames with the time the source gives them, and says whether
// it is live (runs until it ends or the user stops it) and, when it ended,
// whether that was short of what it announced.

#include <opencv2/core.hpp>

#include <memory>
#include <string>

namespace face {

enum class SourceKind {
  kFile,     // a video file (OpenCV's FFmpeg backend)
  kCamera,   // "camera:N" or "/dev/videoN" (V4L2)
  kNetwork,  // rtsp://, rtmp://, http(s)://, tcp://, udp:// (FFmpeg)
  kImages,   // a folder of images (sorted by name) or a pattern such as frames/%06d.png
};

struct SourceFrame {
  cv::Mat bgr;             // 8-bit BGR (grey or 16-bit images are converted)
  double timestamp_s = 0;  // from the source: frame / fps for files and images, its clock for live ones
};

struct SourceOptions {
  double images_fps = 25.0;     // frame rate given to images, which have none
  int network_timeout_ms = 10000;  // to open a network stream, and for each of its frames
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  FrameSource(const FrameSource&) = delete;
  FrameSource& operator=(const FrameSource&) = delete;

  // The next frame; false at the end. Throws std::runtime_error, naming the
  // source, when a frame cannot be read or changes size.
  virtual bool read(SourceFrame& frame) = 0;

  const std::string& name() const { return name_; }
  SourceKind kind() const { return kind_; }
  // Cameras and network streams: no known end, frames arrive in real time.
  bool live() const { return kind_ == SourceKind::kCamera || kind_ == SourceKind::kNetwork; }
  double fps() const { return fps_; }
  cv::Size size() const { return size_; }
  int frames_read() const { return frames_read_; }
  // Frames the source announces (-1 when it does not know, always for live ones).
  virtual int frame_count_hint() const { return -1; }
  // After read() returned false: why the source ended short of what it
  // announced (a truncated file), or empty when it ended as expected.
  virtual std::string early_end() const { return {}; }

 protected:
  FrameSource(std::string name, SourceKind kind) : name_(std::move(name)), kind_(kind) {}
  // Checks the size against the first frame's (which fixes it) and counts the frame.
  void accept(const cv::Mat& bgr);

  double fps_ = 25.0;
  cv::Size size_;
  int frames_read_ = 0;

 private:
  std::string name_;
  SourceKind kind_;
};

// The kind `spec` names (see SourceKind), without opening it.
SourceKind source_kind_of(const std::string& spec);

// Opens `spec` and reads its first frame (so that size and fps are known);
// throws std::runtime_error with one line saying what could not be opened.
std::unique_ptr<FrameSource> open_frame_source(const std::string& spec, const SourceOptions& options = {});

}  // namespace face
