#pragma once
// The contract's output formats (docs/CONTRACT.md) from the tracker's
// results, byte for byte what cca-track writes: TRACK.csv, and JSON lines
// (one object per face and frame, the same fields).

#include "cca_tracker/export.h"
#include "cca_tracker/types.h"
#include "cca_tracker/video.h"

#include <string>

namespace cca_tracker {

// TRACK.csv's header row (newline included) for faces of `vertex_count`
// vertices, face_id column included as cca-track writes it.
CCA_TRACKER_API std::string track_csv_header(int vertex_count);
// One TRACK.csv row (newline included, with result.face_id); `timestamp_s`
// is the frame's time in its video, frame / fps as cca-track writes it.
CCA_TRACKER_API std::string track_csv_row(const FrameResult& result, double timestamp_s);
// A whole TRACK.csv: the header and one row per face and frame of `track`.
CCA_TRACKER_API std::string track_csv(const VideoTrack& track);

// One JSON line (newline included) for face `face_id` of a frame.
CCA_TRACKER_API std::string track_json_line(const FrameResult& result, double timestamp_s, int face_id);

}  // namespace cca_tracker
