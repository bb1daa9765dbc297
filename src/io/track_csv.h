#pragma once
// TRACK.csv (docs/CONTRACT.md): a header row, then one row per frame:
// frame,timestamp,success,confidence,pose_Rx..pose_Tz,<9 unit names>,x_0..x_112,y_0..y_112[,face_id]
// cca-track always writes face_id (0 with one face). The same format carries
// ground truth (truth.csv) from cca-synth; reading also takes its optional
// face_id and visible_fraction columns (several faces: one row per face and
// frame).

#include "model/face_state.h"

#include <Eigen/Core>

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace face {

struct TrackRow {
  int frame = 0;
  double timestamp = 0.0;  // seconds
  bool success = true;
  float confidence = 1.0f;  // [0, 1]
  State state = State::Zero();
  std::vector<Eigen::Vector2f> vertices_in_image;  // one per Candide vertex
  int face_id = 0;                // read from a face_id column (0 without one)
  float visible_fraction = 1.0f;  // read from cca-synth's visible_fraction column (1 without one)
};

// `face_ids`: with the face_id column after y_112 (cca-track's TRACK.csv).
std::string track_csv_header(int vertex_count, bool face_ids = false);
void write_track_row(std::ostream& out, const TrackRow& row, bool face_ids = false);
// The same row as text, newline included.
std::string track_csv_row(const TrackRow& row, bool face_ids = false);

// Throws std::runtime_error naming the file and line on malformed input.
std::vector<TrackRow> read_track_csv(const std::filesystem::path& path);

}  // namespace face
