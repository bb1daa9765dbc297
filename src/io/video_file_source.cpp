// A video file through VideoReader (io/video.h): timestamps are frame / fps,
// as TRACK.csv has always had them, and a file that ends clearly short of
// the frame count its header announces says so.
#include "io/source_openers.h"
#include "io/video.h"

namespace face::sources {
namespace {

class VideoFileSource final : public FrameSource {
 public:
  explicit VideoFileSource(const std::string& path) : FrameSource(path, SourceKind::kFile), reader_(path) {
    fps_ = reader_.fps();
    size_ = reader_.size();
  }
  bool read(SourceFrame& frame) override {
    if (!reader_.read(frame.bgr)) return false;
    frame.timestamp_s = frames_read_ / fps_;
    accept(frame.bgr);
    return true;
  }
  int frame_count_hint() const override { return reader_.frame_count_hint(); }
  std::string early_end() const override { return reader_.early_end_message(); }

 private:
  VideoReader reader_;
};

}  // namespace

std::unique_ptr<FrameSource> open_video_file(const std::string& path) {
  return std::make_unique<VideoFileSource>(path);
}

}  // namespace face::sources
