#pragma once
// TRACK.csv (docs/CONTRACT.md): a header row, then one row per frame:
// frame,timestamp,success,confidence,pose_Rx..pose_Tz,<9 unit names>,x_0..x_112,y_0..y_112
// The same format carries ground truth (truth.csv) from cca-synth.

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
};

std::string track_csv_header(int vertex_count);
void write_track_row(std::ostream& out, const TrackRow& row);
// The same row as text, newline included.
std::string track_csv_row(const TrackRow& row);

// Throws std::runtime_error naming the file and line on malformed input.
std::vector<TrackRow> read_track_csv(const std::filesystem::path& path);

}  // namespace face
