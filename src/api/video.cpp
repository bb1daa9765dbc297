// track_video: a SourceTracker of one source fed by a decoder running
// ahead, as cca-track reads each of its inputs, so that both give the same
// rows.
#include "cca_tracker/video.h"

#include "api/errors.h"
#include "cca_tracker/sources.h"
#include "io/decode_ahead.h"
#include "io/frame_source.h"

#include <cmath>
#include <deque>
#include <string>

namespace cca_tracker {
namespace {

constexpr int kDecodeAhead = 4;  // frames decoded ahead of the tracker, as cca-track

void check_at_least(int value, int least, const char* name) {
  if (value < least)
    throw Error(std::string("VideoOptions::") + name + " must be " + std::to_string(least) + " or more, not " +
                std::to_string(value));
}

}  // namespace

void VideoOptions::check() const {
  check_at_least(max_frames, 0, "max_frames");
  check_at_least(max_faces, 1, "max_faces");
  check_at_least(detect_every, 1, "detect_every");
  check_at_least(forget_after, 1, "forget_after");
  check_at_least(init_frames, 1, "init_frames");
  if (max_faces > 64) throw Error("VideoOptions::max_faces must be 64 or fewer, not " + std::to_string(max_faces));
  if (init_frames > 1000) throw Error("VideoOptions::init_frames must be 1000 or fewer, not " + std::to_string(init_frames));
  if (!(std::abs(init_pitch_deg) <= 90.0f))
    throw Error("VideoOptions::init_pitch_deg must be in [-90, 90], not " + std::to_string(init_pitch_deg));
  if (!(init_pitch_sigma_deg >= 0.0f) || !std::isfinite(init_pitch_sigma_deg))
    throw Error("VideoOptions::init_pitch_sigma_deg must be 0 or more, not " + std::to_string(init_pitch_sigma_deg));
}

VideoTrack track_video(const std::string& path, const Start& start, const Model& model, const Options& options,
                       const VideoOptions& video) {
  return detail::translate_errors([&] {
    video.check();
    options.check();
    face::DecodeAhead decoder(face::open_frame_source(path), kDecodeAhead, /*keep_colour=*/false, nullptr,
                              /*keep_up=*/false);
    // Automatic starts fit each face's shape over the first frames (not live).
    const std::size_t wanted = start.kind() == Start::Kind::kAuto && !decoder.source().live()
                                   ? static_cast<std::size_t>(video.init_frames)
                                   : 1;
    std::deque<face::DecodedFrame> backlog;
    for (face::DecodedFrame f; backlog.size() < wanted && decoder.next(f);) backlog.push_back(std::move(f));
    if (backlog.empty()) throw Error("video '" + path + "' has no frame");
    std::vector<cv::Mat> first;
    for (const face::DecodedFrame& f : backlog) first.push_back(f.grey);

    SourceTracker sources(model, options);
    VideoTrack out;
    out.fps = decoder.source().fps();
    out.width = decoder.source().size().width;
    out.height = decoder.source().size().height;
    out.backend = sources.backend_name();
    auto add = [&](SourceRows rows) {
      for (FrameResult& r : rows.faces) out.frames.push_back(std::move(r));
      ++out.frame_count;
    };
    add(sources.add_source(start, first, video));
    backlog.pop_front();

    bool ended = false;
    while (video.max_frames == 0 || out.frame_count < video.max_frames) {
      face::DecodedFrame f;
      if (!backlog.empty()) {
        f = std::move(backlog.front());
        backlog.pop_front();
      } else if (!decoder.next(f)) {
        ended = true;
        break;
      }
      const SourceFrame frame{0, f.grey, {}, f.timestamp_s};
      add(std::move(sources.track(std::span<const SourceFrame>(&frame, 1)).front()));
    }
    out.face_count = sources.face_count(0);
    out.end_message = ended ? decoder.source().early_end() : "";
    out.ended_early = !out.end_message.empty();
    return out;
  });
}

VideoTrack track_video(const std::string& path, const Start& start, const Model& model, const Options& options,
                       int max_frames) {
  VideoOptions video;
  video.max_frames = max_frames;
  return track_video(path, start, model, options, video);
}

}  // namespace cca_tracker
