#include "cca_tracker/video.h"

#include "api/errors.h"
#include "cca_tracker/tracker.h"
#include "io/video.h"

namespace cca_tracker {

VideoTrack track_video(const std::string& path, const Start& start, const Model& model, const Options& options,
                       int max_frames) {
  return detail::translate_errors([&] {
    if (max_frames < 0) throw Error("track_video: max_frames must be 0 (all) or more, not " + std::to_string(max_frames));
    face::VideoReader video(path);
    cv::Mat frame;
    if (!video.read(frame)) throw Error("video '" + path + "' has no frame");
    Tracker tracker(model, options);
    tracker.add_stream(start, frame);

    VideoTrack out;
    out.fps = video.fps();
    out.width = video.size().width;
    out.height = video.size().height;
    out.backend = tracker.backend_name();
    out.frames.push_back(tracker.latest(0));
    while (max_frames == 0 || static_cast<int>(out.frames.size()) < max_frames) {
      if (!video.read(frame)) {
        out.ended_early = video.ended_early();
        out.end_message = video.early_end_message();
        break;
      }
      out.frames.push_back(tracker.track(frame));
    }
    return out;
  });
}

}  // namespace cca_tracker
