#include "cca_tracker/tracker.h"

#include "api/errors.h"
#include "api/frames.h"
#include "api/model_data.h"
#include "api/results.h"
#include "api/start_resolver.h"
#include "api/tracker_core.h"
#include "track/multi_tracker.h"

#include <memory>
#include <string>

namespace cca_tracker {
namespace {

std::string stream_frame(int stream) { return "the frame of stream " + std::to_string(stream); }

std::string size_text(cv::Size size) { return std::to_string(size.width) + "x" + std::to_string(size.height); }

}  // namespace

struct Tracker::Impl {
  struct Stream {
    face::InitialFace start;
    cv::Size size;
    cv::Mat grey;  // the frame the backend last read; kept until the next one
    FrameResult latest;
  };

  Impl(const Model& m, const Options& o)
      : model(m), options(o), initial(model.data().model, options.detector, [this](const std::string& line) {
          if (options.log) options.log(line);
        }),
        starts(model.data().model, initial, options) {
    detail::TrackerCore core = detail::make_tracker_core(model, options);
    tracker = std::move(core.tracker);
    backend_name = std::move(core.backend_name);
    if (options.relocate)
      tracker->set_relocator([this](int s, const cv::Mat& grey) { return initial.relocate(grey, streams.at(s).start); });
  }

  int add(const Start& start, const cv::Mat& first, const cv::Mat& first_grey) {
    Stream stream;
    stream.start = starts.resolve(start, first);
    stream.size = first_grey.size();
    stream.grey = first_grey;
    const face::FaceGeometry geometry(model.data().model, stream.start.shape_units);
    const int index = tracker->add_stream(geometry, stream.start.camera, stream.start.state, stream.grey);
    if (index != static_cast<int>(streams.size())) throw Error("internal: stream index out of step");
    face::TrackedFrame first_frame;
    first_frame.state = tracker->state(index);
    streams.push_back(std::move(stream));
    streams.back().latest = result_of(first_frame, index, 0);
    return index;
  }

  // Every stream's next frame, each already checked and converted by `grey_of(s)`.
  template <typename GreyOf>
  std::vector<FrameResult> track(size_t count, const GreyOf& grey_of) {
    if (count != streams.size())
      throw Error("track: " + std::to_string(count) + " frames given for " + std::to_string(streams.size()) +
                  " streams (one per stream)");
    std::vector<cv::Mat> greys(count);
    for (size_t s = 0; s < count; ++s) {
      greys[s] = grey_of(s);
      if (greys[s].size() != streams[s].size)
        throw Error(stream_frame(static_cast<int>(s)) + " is " + size_text(greys[s].size()) + "; the stream started on " +
                    size_text(streams[s].size));
    }
    const std::vector<face::TrackedFrame> tracked = tracker->track(greys);
    std::vector<FrameResult> out(count);
    for (size_t s = 0; s < count; ++s) {
      Stream& stream = streams[s];
      stream.grey = greys[s];
      stream.latest = result_of(tracked[s], static_cast<int>(s), stream.latest.frame + 1);
      out[s] = stream.latest;
    }
    return out;
  }

  FrameResult result_of(const face::TrackedFrame& t, int s, int frame) {
    tracker->geometry(s).vertices_in_image(t.state, tracker->camera(s), vertices);
    return detail::frame_result(t, frame, 0, vertices);
  }

  const Stream& stream(int s) const {
    if (s < 0 || s >= static_cast<int>(streams.size()))
      throw Error("no stream " + std::to_string(s) + " (the tracker has " + std::to_string(streams.size()) + ")");
    return streams[s];
  }

  Model model;
  Options options;
  face::InitialFaces initial;    // the detector: starts and relocation
  detail::StartResolver starts;  // reads `model`, `initial` and `options`, declared before it
  std::string backend_name;
  std::unique_ptr<face::MultiTracker> tracker;
  std::vector<Stream> streams;
  std::vector<Eigen::Vector2f> vertices;  // scratch for result_of
};

Tracker::Tracker(const Model& model, const Options& options)
    : impl_(detail::translate_errors([&] { return std::make_unique<Impl>(model, options); })) {}

Tracker::~Tracker() = default;
Tracker::Tracker(Tracker&&) noexcept = default;
Tracker& Tracker::operator=(Tracker&&) noexcept = default;

int Tracker::add_stream(const Start& start, const cv::Mat& first_frame) {
  return detail::translate_errors([&] {
    detail::check_frame(first_frame, "the first frame");
    return impl_->add(start, first_frame, detail::owned_grey(first_frame));
  });
}

int Tracker::add_stream(const Start& start, const GreyImage& first_frame) {
  return detail::translate_errors([&] {
    const cv::Mat grey = detail::view_of(first_frame, "the first frame").clone();
    return impl_->add(start, grey, grey);
  });
}

std::vector<FrameResult> Tracker::track(std::span<const cv::Mat> frames) {
  return detail::translate_errors([&] {
    for (size_t s = 0; s < frames.size(); ++s) detail::check_frame(frames[s], stream_frame(static_cast<int>(s)));
    return impl_->track(frames.size(), [&](size_t s) { return detail::owned_grey(frames[s]); });
  });
}

std::vector<FrameResult> Tracker::track(std::span<const GreyImage> frames) {
  return detail::translate_errors([&] {
    std::vector<cv::Mat> views;
    for (size_t s = 0; s < frames.size(); ++s) views.push_back(detail::view_of(frames[s], stream_frame(static_cast<int>(s))));
    return impl_->track(frames.size(), [&](size_t s) { return views[s].clone(); });
  });
}

FrameResult Tracker::track(const cv::Mat& frame) { return track(std::span<const cv::Mat>(&frame, 1)).front(); }

FrameResult Tracker::track(const GreyImage& frame) { return track(std::span<const GreyImage>(&frame, 1)).front(); }

int Tracker::stream_count() const { return static_cast<int>(impl_->streams.size()); }

const FrameResult& Tracker::latest(int stream) const {
  return detail::translate_errors([&]() -> const FrameResult& { return impl_->stream(stream).latest; });
}

const std::string& Tracker::backend_name() const { return impl_->backend_name; }

const Model& Tracker::model() const { return impl_->model; }

}  // namespace cca_tracker
