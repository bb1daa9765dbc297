// The public formats over the writers cca-track uses (src/io/), so that the
// library, the Python module and the tools print the same bytes.
#include "cca_tracker/formats.h"

#include "api/errors.h"
#include "io/track_csv.h"
#include "io/track_jsonl.h"

namespace cca_tracker {
namespace {

face::TrackRow row_of(const FrameResult& r, double timestamp_s) {
  face::TrackRow row;
  row.frame = r.frame;
  row.timestamp = timestamp_s;
  row.success = r.success;
  row.confidence = r.confidence;
  row.face_id = r.face_id;
  for (int k = 0; k < kPoseSize; ++k) row.state[k] = r.pose[k];
  for (int k = 0; k < kAnimationSize; ++k) row.state[kPoseSize + k] = r.animation[k];
  row.vertices_in_image.reserve(r.vertices.size());
  for (const Point2& p : r.vertices) row.vertices_in_image.emplace_back(p.x, p.y);
  return row;
}

}  // namespace

std::string track_csv_header(int vertex_count) {
  if (vertex_count < 0) throw Error("track_csv_header: vertex_count must not be negative");
  return face::track_csv_header(vertex_count, /*face_ids=*/true) + "\n";
}

std::string track_csv_row(const FrameResult& result, double timestamp_s) {
  return face::track_csv_row(row_of(result, timestamp_s), /*face_ids=*/true);
}

std::string track_csv(const VideoTrack& track) {
  if (track.frames.empty()) throw Error("track_csv: the track has no frame");
  if (!(track.fps > 0)) throw Error("track_csv: the track's fps must be positive, not " + std::to_string(track.fps));
  const size_t vertices = track.frames.front().vertices.size();
  std::string text = track_csv_header(static_cast<int>(vertices));
  for (const FrameResult& r : track.frames) {
    if (r.vertices.size() != vertices) throw Error("track_csv: frames with different vertex counts");
    text += track_csv_row(r, r.frame / track.fps);
  }
  return text;
}

std::string track_json_line(const FrameResult& result, double timestamp_s, int face_id) {
  face::TrackRow row = row_of(result, timestamp_s);
  row.face_id = face_id;
  return face::track_json_line(row) + "\n";
}

}  // namespace cca_tracker
