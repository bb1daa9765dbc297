#include "faces/source_faces.h"

#include "model/face_geometry.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace face {
namespace {

// One face: never ended, and relocated wherever the detector finds a face
// (as cca-track has always done), so that TRACK.csv has a row per frame.
RosterOptions one_face_never_ends(RosterOptions o) {
  if (o.max_faces == 1) {
    o.forget_after = INT_MAX;
    o.return_distance = std::numeric_limits<float>::infinity();
  }
  return o;
}

std::vector<cv::Rect2f> boxes_of(std::span<const FaceDetection> detections) {
  std::vector<cv::Rect2f> boxes;
  for (const FaceDetection& d : detections) boxes.emplace_back(d.box);
  return boxes;
}

}  // namespace

cv::Rect2f image_box(const TrackRow& row) {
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

SourceFaces::SourceFaces(InitialFaces& initial, const RosterOptions& roster, std::string name)
    : initial_(initial), roster_options_(roster), name_(std::move(name)), roster_(one_face_never_ends(roster)) {}

void SourceFaces::find_start(std::span<const cv::Mat> first) { find_start(first, initial_.auto_fit()); }

void SourceFaces::find_start(std::span<const cv::Mat> first, const LandmarkSequenceFitOptions& fit) {
  if (first.empty()) throw std::invalid_argument("SourceFaces::find_start needs frame 0");
  if (!several()) {
    // A face that is not there yet (a title, a fade-in, a camera started
    // before its user sat down) is looked for every detect_every frames.
    std::optional<InitialFace> found = initial_.find_auto(first, name_, fit);
    start_faces_.clear();
    if (found) {
      start_faces_.push_back(std::move(*found));
    } else {
      searched_frame_ = 0;  // just searched
      initial_.log("no face in frame 0 of " + name_ + " (" + initial_.why_not() + "); looking for one every " +
                   std::to_string(roster_options_.detect_every) + " frames");
    }
    return;
  }
  AutoInitializer& detector = initial_.detector();
  fit.Check();
  std::vector<AutoInit> found = detector.initialize_sequence_all(first, fit);
  const auto room = static_cast<std::size_t>(roster_options_.max_faces);
  if (found.size() > room) {  // the largest, still left to right
    std::stable_sort(found.begin(), found.end(),
                     [](const AutoInit& a, const AutoInit& b) { return a.detection.box.area() > b.detection.box.area(); });
    found.resize(room);
    std::stable_sort(found.begin(), found.end(),
                     [](const AutoInit& a, const AutoInit& b) { return a.detection.box.x < b.detection.box.x; });
  }
  start_faces_.clear();
  for (const AutoInit& a : found) start_faces_.push_back(a.face);
  searched_frame_ = 0;  // just searched
  std::string line = std::to_string(found.size()) + (found.size() == 1 ? " face" : " faces") + " found in frame 0 of " +
                     name_ + " by " + std::string(detector.detector().name());
  if (first.size() > 1) line += ", each fitted over the landmarks of " + std::to_string(first.size()) + " frames";
  initial_.log(line);
}

void SourceFaces::set_start(std::vector<InitialFace> faces, const std::string& from) {
  if (static_cast<int>(faces.size()) > roster_options_.max_faces)
    throw std::runtime_error("'" + from + "' has " + std::to_string(faces.size()) + " faces, more than --max-faces " +
                             std::to_string(roster_options_.max_faces));
  start_faces_ = std::move(faces);
}

std::vector<FaceRow> SourceFaces::start(MultiTracker& tracker, const TimedFrame& frame0) {
  tracker_ = &tracker;
  frame_ = frame0;
  for (const InitialFace& face : start_faces_) add_face(face, frame_->grey);
  start_faces_.clear();
  if (searching()) search(frame_->grey);
  return finish_frame({});
}

void SourceFaces::add_face(const InitialFace& init, const cv::Mat& grey) {
  Face f;
  f.init = init;
  f.stream = tracker_->add_stream_async(FaceGeometry(initial_.model(), init.shape_units), init.camera,
                                        init.state, grey);
  TrackRow at_start;
  tracker_->geometry(f.stream).vertices_in_image(init.state, init.camera, at_start.vertices_in_image);
  f.id = roster_.add(image_box(at_start));
  f.first_frame = frame_->index;
  faces_.push_back(std::move(f));
}

const std::vector<FaceDetection>& SourceFaces::detections(const cv::Mat& grey) {
  const int index = frame_ ? frame_->index : 0;
  if (detected_frame_ != index) {
    detections_ = initial_.detector().detect_all(grey);
    detected_frame_ = index;
  }
  return detections_;
}

void SourceFaces::search(const cv::Mat& grey) {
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
    const std::optional<AutoInit> fitted = initial_.detector().fit(grey, found[u.detection]);
    if (fitted) add_face(fitted->face, grey);
  }
}

std::vector<StreamFrame> SourceFaces::streams_to_track(const TimedFrame& frame, bool keep_up, bool& waits) {
  waits = false;
  listed_.clear();
  frame_ = frame;
  if (searching()) search(frame_->grey);
  std::vector<StreamFrame> out;
  for (const Face& f : faces_) {
    if (f.ended || f.first_frame == frame_->index) continue;
    if (!tracker_->ready(f.stream)) {
      if (keep_up) continue;  // reported as untracked: the camera does not wait
      waits = true;
      listed_.clear();
      return {};
    }
    out.push_back({f.stream, frame_->grey});
    listed_.push_back(f.id);
  }
  return out;
}

std::vector<FaceRow> SourceFaces::skip_frame(const TimedFrame& frame) {
  listed_.clear();
  frame_ = frame;
  return finish_frame({});
}

std::optional<int> SourceFaces::training_stream() const {
  for (const Face& f : faces_)
    if (!f.ended && !tracker_->ready(f.stream)) return f.stream;
  return std::nullopt;
}

FaceRow SourceFaces::row_of(const Face& face, const TrackedFrame& t) const {
  FaceRow out{TrackRow{}, t};
  TrackRow& row = out.row;
  row.frame = frame_->index;
  row.timestamp = frame_->timestamp_s;
  row.success = t.success;
  row.confidence = t.confidence;
  row.state = t.state;
  row.face_id = face.id;
  tracker_->geometry(face.stream).vertices_in_image(t.state, tracker_->camera(face.stream), row.vertices_in_image);
  return out;
}

std::vector<FaceRow> SourceFaces::finish_frame(std::span<const TrackedFrame> results) {
  if (!frame_) throw std::logic_error("SourceFaces::finish_frame without a frame");
  if (results.size() != listed_.size())
    throw std::logic_error("SourceFaces::finish_frame: " + std::to_string(results.size()) + " results for " +
                           std::to_string(listed_.size()) + " streams listed");
  std::vector<FaceRow> rows;
  for (Face& f : faces_) {
    if (f.ended) continue;
    TrackedFrame t;
    const auto listed = std::find(listed_.begin(), listed_.end(), f.id);
    if (f.first_frame == frame_->index) {
      t.state = tracker_->state(f.stream);  // where it was found
    } else if (listed != listed_.end()) {
      t = results[static_cast<std::size_t>(listed - listed_.begin())];
    } else {
      t = tracker_->untracked(f.stream);  // dropped live frame, or a model still training
    }
    rows.push_back(row_of(f, t));
    if (f.first_frame != frame_->index) {
      roster_.observe(f.id, t.success, image_box(rows.back().row));
      f.ended = roster_.face(f.id).status == FaceRoster::Status::kEnded;
    }
    lost_ += !t.success;
    relocated_ += t.relocated;
    retrained_ += t.retrained;
  }
  listed_.clear();
  frame_.reset();
  return rows;
}

bool SourceFaces::owns(int stream) const {
  return std::any_of(faces_.begin(), faces_.end(), [&](const Face& f) { return f.stream == stream; });
}

std::optional<State> SourceFaces::relocate(int stream, const cv::Mat& grey) {
  const auto face = std::find_if(faces_.begin(), faces_.end(), [&](const Face& f) { return f.stream == stream; });
  if (face == faces_.end()) return std::nullopt;
  if (!several()) return initial_.relocate(grey, face->init);
  const std::vector<FaceDetection>& found = detections(grey);
  const std::optional<int> near = roster_.relocation_for(face->id, boxes_of(found));
  if (!near) return std::nullopt;
  InitSpec known;
  known.camera = face->init.camera;
  known.shape_units = face->init.shape_units;
  const std::optional<AutoInit> fitted = initial_.detector().fit(grey, found[*near], known);
  if (!fitted) return std::nullopt;
  return fitted->face.state;
}

}  // namespace face
