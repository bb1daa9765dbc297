#include "video_job.h"

#include "io/track_jsonl.h"
#include "model/face_geometry.h"
#include "synth/overlay.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <climits>
#include <cmath>
#include <iostream>
#include <limits>
#include <stdexcept>

namespace face::tools {
namespace {

// One face: never ended, and relocated wherever the detector finds a face
// (as cca-track has always done), so that TRACK.csv has a row per frame.
RosterOptions roster_options(RosterOptions o) {
  if (o.max_faces == 1) {
    o.forget_after = INT_MAX;
    o.return_distance = std::numeric_limits<float>::infinity();
  }
  return o;
}

}  // namespace

VideoJob::VideoJob(std::string spec, JobSettings settings, const JobContext& context)
    : spec_(std::move(spec)), settings_(std::move(settings)), context_(context),
      roster_(roster_options(settings_.roster)) {
  // Outputs first: an unwritable path fails before any decoding or training.
  if (!settings_.csv_path.empty()) {
    csv_ = std::make_unique<AtomicTextFile>(settings_.csv_path);
    csv_->stream() << track_csv_header(context_.model.vertex_count(), /*face_ids=*/true) << "\n";
  }
  std::unique_ptr<FrameSource> source;
  try {
    source = open_frame_source(spec_, settings_.source);
  } catch (const std::exception& e) {
    fail(e.what());
    return;
  }
  if (!settings_.overlay_path.empty())
    overlay_ = std::make_unique<AtomicVideoWriter>(settings_.overlay_path, source->fps(), source->size(),
                                                   VideoCodec::kH264);
  decoder_ = std::make_unique<DecodeAhead>(std::move(source), settings_.decode_ahead, overlay_ != nullptr,
                                           &context_.signal, settings_.keep_up);
}

bool VideoJob::live() const { return decoder_ && decoder_->source().live(); }

bool VideoJob::keeps_up() const { return decoder_ && decoder_->keeps_up(); }

int VideoJob::frame_count_hint() const {
  if (!decoder_) return 0;
  const int hint = decoder_->source().frame_count_hint();
  return settings_.max_frames > 0 && (hint < 0 || hint > settings_.max_frames) ? settings_.max_frames : hint;
}

void VideoJob::fail(const std::string& why) {
  status_ = Status::kFailed;
  failure_ = why;
  if (decoder_) decoder_->stop();
}

bool VideoJob::owns(int stream) const {
  return std::any_of(faces_.begin(), faces_.end(), [&](const Face& f) { return f.stream == stream; });
}

void VideoJob::find_start() {
  if (!running()) return;
  try {
    // --init auto fits each face's shape over the first frames (not worth the delay live).
    const std::size_t wanted =
        settings_.init == "auto" && !live() ? static_cast<std::size_t>(context_.initial_faces.auto_frames()) : 1;
    for (DecodedFrame f; backlog_.size() < wanted && decoder_->next(f);)
      if (!f.dropped) backlog_.push_back(std::move(f));
    if (backlog_.empty()) return fail("'" + spec_ + "' has no frame");
    frame_ = std::move(backlog_.front());
    backlog_.pop_front();
    std::vector<cv::Mat> first{frame_->grey};
    for (const DecodedFrame& f : backlog_) first.push_back(f.grey);
    if (settings_.init != "auto") {
      start_faces_ = context_.initial_faces.resolve_faces(settings_.init, first, spec_);
      if (static_cast<int>(start_faces_.size()) > settings_.roster.max_faces)
        throw std::runtime_error("'" + settings_.init + "' has " + std::to_string(start_faces_.size()) +
                                 " faces, more than --max-faces " + std::to_string(settings_.roster.max_faces));
    } else if (settings_.roster.max_faces == 1) {
      start_faces_ = {context_.initial_faces.resolve(settings_.init, first, spec_)};
    } else {
      find_start_faces(first);
    }
  } catch (const std::exception& e) {
    fail(e.what());
  }
}

void VideoJob::start() {
  if (!running()) return;
  try {
    for (const InitialFace& face : start_faces_) add_face(face, frame_->grey);
    start_faces_.clear();
    if (settings_.roster.max_faces > 1) search(frame_->grey);
    finish_frame({});
  } catch (const std::exception& e) {
    fail(e.what());
  }
}

void VideoJob::find_start_faces(std::span<const cv::Mat> first) {
  AutoInitializer& detector = context_.initial_faces.detector();
  std::vector<AutoInit> found = detector.initialize_sequence_all(first, context_.initial_faces.auto_fit());
  if (static_cast<int>(found.size()) > settings_.roster.max_faces) {  // the largest, still left to right
    std::stable_sort(found.begin(), found.end(),
                     [](const AutoInit& a, const AutoInit& b) { return a.detection.box.area() > b.detection.box.area(); });
    found.resize(static_cast<std::size_t>(settings_.roster.max_faces));
    std::stable_sort(found.begin(), found.end(),
                     [](const AutoInit& a, const AutoInit& b) { return a.detection.box.x < b.detection.box.x; });
  }
  for (const AutoInit& a : found) start_faces_.push_back(a.face);
  searched_frame_ = 0;  // just searched
  std::cerr << "cca-track: " << found.size() << (found.size() == 1 ? " face" : " faces") << " found in frame 0 of "
            << spec_ << " by " << detector.detector().name();
  if (first.size() > 1) std::cerr << ", each fitted over the landmarks of " << first.size() << " frames";
  std::cerr << "\n";
}

void VideoJob::add_face(const InitialFace& init, const cv::Mat& grey) {
  Face f;
  f.init = init;
  f.stream = context_.tracker->add_stream_async(FaceGeometry(context_.model, init.shape_units), init.camera, init.state,
                                               grey);
  TrackRow at_start;
  context_.tracker->geometry(f.stream).vertices_in_image(init.state, init.camera, at_start.vertices_in_image);
  f.id = roster_.add(box_of(at_start));
  f.first_frame = frame_ ? frame_->index : 0;
  faces_.push_back(std::move(f));
}

const std::vector<FaceDetection>& VideoJob::detections(const cv::Mat& grey) {
  const int index = frame_ ? frame_->index : 0;
  if (detected_frame_ != index) {
    detections_ = context_.initial_faces.detector().detect_all(grey);
    detected_frame_ = index;
  }
  return detections_;
}

void VideoJob::search(const cv::Mat& grey) {
  const int index = frame_->index;
  if (searched_frame_ == index || !roster_.search_due(index)) return;
  searched_frame_ = index;
  const std::vector<FaceDetection>& found = detections(grey);
  const std::vector<cv::Rect2f> boxes = boxes_of(found);
  std::vector<FaceRoster::Unclaimed> unclaimed = roster_.unclaimed(boxes);
  // New faces get their ids left to right.
  std::stable_sort(unclaimed.begin(), unclaimed.end(),
                   [&](const auto& a, const auto& b) { return boxes[a.detection].x < boxes[b.detection].x; });
  for (const FaceRoster::Unclaimed& u : unclaimed) {
    if (u.id >= 0) {  // an ended face back near where it left: the tracker relocates it
      roster_.resume(u.id);
      faces_[static_cast<std::size_t>(u.id)].ended = false;
      continue;
    }
    const std::optional<AutoInit> fitted = context_.initial_faces.detector().fit(grey, found[u.detection]);
    if (fitted) add_face(fitted->face, grey);
  }
}

std::vector<cv::Rect2f> VideoJob::boxes_of(std::span<const FaceDetection> detections) {
  std::vector<cv::Rect2f> boxes;
  for (const FaceDetection& d : detections) boxes.emplace_back(d.box);
  return boxes;
}

bool VideoJob::has_frame() {
  if (!running()) return false;
  if (frame_) return true;
  for (;;) {
    DecodedFrame f;
    if (!backlog_.empty()) {
      f = std::move(backlog_.front());
      backlog_.pop_front();
    } else {
      DecodeAhead::Poll poll;
      try {
        poll = decoder_->poll(f);
      } catch (const std::exception& e) {
        fail(e.what());
        return false;
      }
      if (poll == DecodeAhead::Poll::kWaiting) return false;
      if (poll == DecodeAhead::Poll::kEnded) {
        status_ = Status::kEnded;
        return false;
      }
    }
    if (settings_.max_frames > 0 && f.index >= settings_.max_frames) {
      status_ = Status::kEnded;
      decoder_->stop();
      return false;
    }
    frame_ = std::move(f);
    if (!frame_->dropped) return true;
    // A live frame that came while the tracker was behind: reported, not tracked.
    ++dropped_;
    finish_frame({});
  }
}

std::vector<StreamFrame> VideoJob::streams_to_track(bool& waits) {
  waits = false;
  listed_.clear();
  if (settings_.roster.max_faces > 1) search(frame_->grey);
  std::vector<StreamFrame> out;
  for (const Face& f : faces_) {
    if (f.ended || f.first_frame == frame_->index) continue;
    if (!context_.tracker->ready(f.stream)) {
      if (keeps_up()) continue;  // reported as untracked: the camera does not wait
      waits = true;
      listed_.clear();
      return {};
    }
    out.push_back({f.stream, frame_->grey});
    listed_.push_back(f.id);
  }
  return out;
}

std::optional<int> VideoJob::training_stream() const {
  for (const Face& f : faces_)
    if (!f.ended && !context_.tracker->ready(f.stream)) return f.stream;
  return std::nullopt;
}

cv::Rect2f VideoJob::box_of(const TrackRow& row) {
  float x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  for (const Eigen::Vector2f& v : row.vertices_in_image) {
    if (!v.allFinite()) continue;
    x0 = std::min(x0, v.x());
    y0 = std::min(y0, v.y());
    x1 = std::max(x1, v.x());
    y1 = std::max(y1, v.y());
  }
  return x1 >= x0 ? cv::Rect2f(x0, y0, x1 - x0, y1 - y0) : cv::Rect2f();
}

TrackRow VideoJob::row_of(const Face& face, const TrackedFrame& t) const {
  TrackRow row;
  row.frame = frame_->index;
  row.timestamp = frame_->timestamp_s;
  row.success = t.success;
  row.confidence = t.confidence;
  row.state = t.state;
  row.face_id = face.id;
  context_.tracker->geometry(face.stream).vertices_in_image(t.state, context_.tracker->camera(face.stream),
                                                           row.vertices_in_image);
  return row;
}

void VideoJob::finish_frame(std::span<const TrackedFrame> results) {
  std::vector<TrackRow> rows;
  for (Face& f : faces_) {
    if (f.ended) continue;
    TrackedFrame t;
    const auto listed = std::find(listed_.begin(), listed_.end(), f.id);
    if (f.first_frame == frame_->index) {
      t.state = context_.tracker->state(f.stream);  // where it was found
    } else if (listed != listed_.end()) {
      t = results[static_cast<std::size_t>(listed - listed_.begin())];
    } else {
      t = context_.tracker->untracked(f.stream);  // dropped live frame, or a model still training
    }
    rows.push_back(row_of(f, t));
    if (f.first_frame != frame_->index) {
      roster_.observe(f.id, t.success, box_of(rows.back()));
      f.ended = roster_.face(f.id).status == FaceRoster::Status::kEnded;
    }
    lost_ += !t.success;
    relocated_ += t.relocated;
    retrained_ += t.retrained;
  }
  listed_.clear();
  write_rows(rows);
  frame_.reset();
  ++frames_;
}

void VideoJob::write_rows(std::vector<TrackRow>& rows) {
  for (const TrackRow& row : rows) {
    if (csv_) write_track_row(csv_->stream(), row, /*face_ids=*/true);
    if (context_.json_lines) *context_.json_lines << track_json_line(row, spec_) << '\n';
  }
  if (context_.json_lines) context_.json_lines->flush();
  if (!overlay_) return;
  cv::Mat& bgr = frame_->bgr;
  if (bgr.empty()) bgr = cv::Mat(decoder_->source().size(), CV_8UC3, cv::Scalar::all(0));  // a dropped frame
  for (const TrackRow& row : rows) {
    synth::draw_tracked_mesh(bgr, row, context_.model.triangles);
    const cv::Rect2f box = box_of(row);
    if (box.area() > 0)
      cv::putText(bgr, std::to_string(row.face_id), cv::Point(static_cast<int>(box.x), static_cast<int>(box.y) - 4),
                  cv::FONT_HERSHEY_SIMPLEX, 0.6, row.success ? cv::Scalar(0, 255, 0) : cv::Scalar(0, 0, 255), 2,
                  cv::LINE_AA);
  }
  overlay_->write(bgr);
}

std::optional<State> VideoJob::relocate(int stream, const cv::Mat& grey) {
  const auto face = std::find_if(faces_.begin(), faces_.end(), [&](const Face& f) { return f.stream == stream; });
  if (face == faces_.end()) return std::nullopt;
  if (settings_.roster.max_faces == 1) return context_.initial_faces.relocate(grey, face->init);
  const std::vector<FaceDetection>& found = detections(grey);
  const std::vector<cv::Rect2f> boxes = boxes_of(found);
  const std::optional<int> near = roster_.relocation_for(face->id, boxes);
  if (!near) return std::nullopt;
  InitSpec known;
  known.camera = face->init.camera;
  known.shape_units = face->init.shape_units;
  const std::optional<AutoInit> fitted = context_.initial_faces.detector().fit(grey, found[*near], known);
  if (!fitted) return std::nullopt;
  return fitted->face.state;
}

bool VideoJob::close(const std::string& tool) {
  const bool ended_short = status_ != Status::kFailed && decoder_ && decoder_->finished() &&
                           !decoder_->source().early_end().empty();
  const std::string early = ended_short ? decoder_->source().early_end() : "";
  decoder_.reset();  // stops decoding
  if (status_ == Status::kRunning) status_ = Status::kEnded;
  if (frames_ == 0) {
    std::cerr << tool << ": error: " << (failure_.empty() ? "'" + spec_ + "' gave no frame" : failure_)
              << "; nothing written for it\n";
    return false;
  }
  if (overlay_) overlay_->commit();
  const std::string where = csv_ ? " in " + settings_.csv_path : "";
  if (csv_) csv_->commit();
  std::cerr << tool << ": " << frames_ << " frames of " << spec_ << (csv_ ? " written" : " tracked") << ", "
            << faces_.size() << (faces_.size() == 1 ? " face, " : " faces, ") << lost_ << " lost, " << relocated_
            << " restarted from the detector, " << retrained_ << " retrained";
  if (dropped_ > 0) std::cerr << ", " << dropped_ << " dropped (the tracker fell behind the live source)";
  std::cerr << "\n";
  if (status_ == Status::kFailed) {
    std::cerr << tool << ": error: " << failure_ << "; the " << frames_ << " frames before it are" << where << "\n";
    return false;
  }
  if (ended_short) {
    std::cerr << tool << ": error: " << early << "; the " << frames_ << " frames before it are" << where << "\n";
    return false;
  }
  return true;
}

}  // namespace face::tools
