// SourceTracker: one SourceFaces (faces/source_faces.h, what cca-track runs
// each input through) per source, all on one MultiTracker.
#include "cca_tracker/sources.h"

#include "api/errors.h"
#include "api/frames.h"
#include "api/model_data.h"
#include "api/results.h"
#include "api/start_resolver.h"
#include "api/tracker_core.h"
#include "faces/source_faces.h"

#include <algorithm>
#include <optional>
#include <string>

namespace cca_tracker {
namespace {

constexpr int kMostAutoFrames = 1000;  // VideoOptions::init_frames' limit; each source takes its own

std::string size_text(cv::Size size) { return std::to_string(size.width) + "x" + std::to_string(size.height); }

face::RosterOptions roster_of(const VideoOptions& faces) {
  face::RosterOptions roster;
  roster.max_faces = faces.max_faces;
  roster.detect_every = faces.detect_every;
  roster.forget_after = faces.forget_after;
  return roster;
}

}  // namespace

struct SourceTracker::Impl {
  struct Source {
    std::unique_ptr<face::SourceFaces> faces;
    cv::Size size;
    int next_frame = 1;
  };

  Impl(const Model& m, const Options& o)
      : model(m), options(o), initial(model.data().model, options.detector, [this](const std::string& line) {
          if (options.log) options.log(line);
        }),
        starts(model.data().model, initial, options) {
    initial.set_auto_frames(kMostAutoFrames);
    core = detail::make_tracker_core(model, options);
    if (options.relocate)
      core.tracker->set_relocator([this](int s, const cv::Mat& grey) -> std::optional<face::State> {
        for (const Source& source : sources)
          if (source.faces->owns(s)) return source.faces->relocate(s, grey);
        return std::nullopt;
      });
  }

  // The faces of frame 0, before the tracker has any stream of them: as cca-track's --init finds them.
  void find_start(face::SourceFaces& faces, const Start& start, std::span<const cv::Mat> first,
                  const VideoOptions& video) {
    if (start.kind() == Start::Kind::kAuto) {
      face::LandmarkSequenceFitOptions fit = initial.auto_fit();  // with this source's pitch prior
      fit.pitch_center_deg = video.init_pitch_deg;
      fit.pitch_sigma_deg = video.init_pitch_sigma_deg;
      faces.find_start(first, fit);
    } else {
      faces.set_start(starts.resolve_faces(start, first.front()),
                      start.kind() == Start::Kind::kInitFile ? start.text() : "the start");
    }
  }

  SourceRows add(const Start& start, std::span<const cv::Mat> greys, const VideoOptions& video) {
    video.check();
    if (greys.empty()) throw Error("add_source: no first frame");
    for (const cv::Mat& g : greys)
      if (g.size() != greys.front().size())
        throw Error("add_source: the first frames differ in size (" + size_text(g.size()) + " and " +
                    size_text(greys.front().size()) + ")");
    const int index = static_cast<int>(sources.size());
    const std::string name = "source " + std::to_string(index);
    Source source{std::make_unique<face::SourceFaces>(initial, roster_of(video), name), greys.front().size(), 1};
    const auto fitted = start.kind() == Start::Kind::kAuto ? std::min<std::size_t>(greys.size(), video.init_frames) : 1;
    find_start(*source.faces, start, greys.first(fitted), video);
    const std::vector<face::FaceRow> rows = source.faces->start(*core.tracker, face::TimedFrame{0, 0.0, greys.front()});
    sources.push_back(std::move(source));
    return rows_of(index, 0, rows);
  }

  std::vector<SourceRows> track(std::span<const SourceFrame> frames) {
    std::vector<cv::Mat> greys;
    std::vector<bool> listed(sources.size(), false);
    for (const SourceFrame& f : frames) {
      const std::string what = "the frame of source " + std::to_string(f.source);
      if (f.source < 0 || f.source >= static_cast<int>(sources.size()))
        throw Error("track: no source " + std::to_string(f.source) + " (there are " + std::to_string(sources.size()) +
                    ")");
      if (listed[static_cast<std::size_t>(f.source)]) throw Error("track: source " + std::to_string(f.source) + " listed twice");
      listed[static_cast<std::size_t>(f.source)] = true;
      if (!f.image.empty()) {
        detail::check_frame(f.image, what);
        greys.push_back(detail::owned_grey(f.image));
      } else {
        greys.push_back(detail::view_of(f.grey, what).clone());
      }
      const cv::Size started = sources[static_cast<std::size_t>(f.source)].size;
      if (greys.back().size() != started)
        throw Error(what + " is " + size_text(greys.back().size()) + "; the source started on " + size_text(started));
    }
    // Every source's streams in one batch; a source whose new face is still
    // training waits for it (its frames are all tracked, as a file's are).
    std::vector<face::StreamFrame> batch;
    std::vector<std::size_t> first;
    for (std::size_t k = 0; k < frames.size(); ++k) {
      Source& source = sources[static_cast<std::size_t>(frames[k].source)];
      const face::TimedFrame frame{source.next_frame, frames[k].timestamp_s, greys[k]};
      std::vector<face::StreamFrame> streams;
      for (bool waits = true; waits;) {
        streams = source.faces->streams_to_track(frame, /*keep_up=*/false, waits);
        if (waits) core.tracker->wait_ready(*source.faces->training_stream());
      }
      first.push_back(batch.size());
      batch.insert(batch.end(), streams.begin(), streams.end());
    }
    std::vector<face::TrackedFrame> results;
    if (!batch.empty()) results = core.tracker->track(batch);
    std::vector<SourceRows> out;
    for (std::size_t k = 0; k < frames.size(); ++k) {
      Source& source = sources[static_cast<std::size_t>(frames[k].source)];
      const std::size_t end = k + 1 < frames.size() ? first[k + 1] : batch.size();
      const auto rows = source.faces->finish_frame(std::span<const face::TrackedFrame>(results).subspan(first[k], end - first[k]));
      out.push_back(rows_of(frames[k].source, source.next_frame++, rows));
    }
    return out;
  }

  static SourceRows rows_of(int source, int frame, const std::vector<face::FaceRow>& rows) {
    SourceRows out{source, frame, {}};
    for (const face::FaceRow& r : rows)
      out.faces.push_back(detail::frame_result(r.tracked, r.row.frame, r.row.face_id, r.row.vertices_in_image));
    return out;
  }

  const Source& source(int s) const {
    if (s < 0 || s >= static_cast<int>(sources.size()))
      throw Error("no source " + std::to_string(s) + " (there are " + std::to_string(sources.size()) + ")");
    return sources[static_cast<std::size_t>(s)];
  }

  Model model;
  Options options;
  face::InitialFaces initial;  // the detector and --init auto's fit, shared by every source
  detail::StartResolver starts;  // the other kinds of Start
  detail::TrackerCore core;
  std::vector<Source> sources;
};

SourceTracker::SourceTracker(const Model& model, const Options& options)
    : impl_(detail::translate_errors([&] { return std::make_unique<Impl>(model, options); })) {}

SourceTracker::~SourceTracker() = default;
SourceTracker::SourceTracker(SourceTracker&&) noexcept = default;
SourceTracker& SourceTracker::operator=(SourceTracker&&) noexcept = default;

SourceRows SourceTracker::add_source(const Start& start, std::span<const cv::Mat> first_frames, const VideoOptions& faces) {
  return detail::translate_errors([&] {
    std::vector<cv::Mat> greys;
    for (const cv::Mat& f : first_frames) {
      detail::check_frame(f, "a first frame");
      greys.push_back(detail::owned_grey(f));
    }
    return impl_->add(start, greys, faces);
  });
}

SourceRows SourceTracker::add_source(const Start& start, const cv::Mat& first_frame, const VideoOptions& faces) {
  return add_source(start, std::span<const cv::Mat>(&first_frame, 1), faces);
}

SourceRows SourceTracker::add_source(const Start& start, const GreyImage& first_frame, const VideoOptions& faces) {
  return detail::translate_errors([&] {
    const cv::Mat grey = detail::view_of(first_frame, "the first frame").clone();
    return impl_->add(start, std::span<const cv::Mat>(&grey, 1), faces);
  });
}

std::vector<SourceRows> SourceTracker::track(std::span<const SourceFrame> frames) {
  return detail::translate_errors([&] { return impl_->track(frames); });
}

int SourceTracker::source_count() const { return static_cast<int>(impl_->sources.size()); }

int SourceTracker::face_count(int source) const {
  return detail::translate_errors([&] { return impl_->source(source).faces->face_count(); });
}

const std::string& SourceTracker::backend_name() const { return impl_->core.backend_name; }

}  // namespace cca_tracker
