#include "cca_tracker/tracker.h"

#include "api/backend_choice.h"
#include "api/errors.h"
#include "api/frames.h"
#include "api/model_data.h"
#include "api/start_resolver.h"
#include "api/tracker_options.h"
#include "backend/vulkan/vulkan_backend.h"
#include "track/multi_tracker.h"

#include <optional>
#include <stdexcept>
#include <string>

namespace cca_tracker {
namespace {

LossReason public_loss(face::LossReason reason) {
  switch (reason) {
    case face::LossReason::kNone: return LossReason::kNone;
    case face::LossReason::kNumeric: return LossReason::kNumeric;
    case face::LossReason::kImplausiblePose: return LossReason::kImplausiblePose;
    case face::LossReason::kOutOfFrame: return LossReason::kOutOfFrame;
    case face::LossReason::kResidual: return LossReason::kResidual;
    case face::LossReason::kTraining: break;  // track() waits for every stream's model
  }
  throw std::logic_error("internal: a frame that was not tracked (" + std::string(face::to_string(reason)) +
                         ") reached the API");
}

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

  Impl(const Model& m, const Options& o) : model(m), options(o), starts(model.data().model, options) {
    options.check();
    const face::BackendLog log = options.log;
    auto backend = face::choose_backend(options.backend, options.device, model.data().layouts, log);
    backend_name = backend->name();
    if (const vkc::DeviceInfo* device = face::vulkan_device_of(*backend)) backend_name += " (" + device->name + ")";
    tracker.emplace(detail::tracker_options(options), std::move(backend), model.data().layouts);
    if (options.relocate)
      tracker->set_relocator([this](int s, const cv::Mat& grey) { return starts.relocate(grey, streams.at(s).start); });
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
    FrameResult r;
    r.frame = frame;
    r.success = t.success;
    r.confidence = t.confidence;
    r.loss = public_loss(t.loss);
    for (int k = 0; k < kPoseSize; ++k) r.pose[k] = t.state[k];
    for (int k = 0; k < kAnimationSize; ++k) r.animation[k] = t.state[kPoseSize + k];
    tracker->geometry(s).vertices_in_image(t.state, tracker->camera(s), vertices);
    r.vertices.reserve(vertices.size());
    for (const Eigen::Vector2f& v : vertices) r.vertices.push_back({v.x(), v.y()});
    r.relocated = t.relocated;
    r.retrained = t.retrained;
    return r;
  }

  const Stream& stream(int s) const {
    if (s < 0 || s >= static_cast<int>(streams.size()))
      throw Error("no stream " + std::to_string(s) + " (the tracker has " + std::to_string(streams.size()) + ")");
    return streams[s];
  }

  Model model;
  Options options;
  detail::StartResolver starts;  // reads `model` and `options`, declared before it
  std::string backend_name;
  std::optional<face::MultiTracker> tracker;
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
