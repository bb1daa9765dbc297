// TRACK.csv's face_id column and the JSON lines' source: a row written and
// read back keeps its face id; a JSON line names its source, escaped (the
// values against the CSV's are track_jsonl_test's).
#include "io/track_csv.h"
#include "io/track_jsonl.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace face {
namespace {

TrackRow sample_row() {
  TrackRow row;
  row.frame = 12;
  row.timestamp = 0.48;
  row.success = true;
  row.confidence = 0.875f;
  for (int k = 0; k < kStateSize; ++k) row.state[k] = 0.1f * static_cast<float>(k) - 0.33f;
  for (int v = 0; v < 3; ++v) row.vertices_in_image.emplace_back(100.25f + static_cast<float>(v), 50.5f - static_cast<float>(v));
  row.face_id = 2;
  return row;
}

TEST(TrackOutput, TheFaceIdColumnIsWrittenAndReadBack) {
  const auto path = std::filesystem::temp_directory_path() / "cca-track-output-test.csv";
  {
    std::ofstream out(path);
    out << track_csv_header(3, /*face_ids=*/true) << "\n";
    write_track_row(out, sample_row(), true);
  }
  const auto rows = read_track_csv(path);
  std::filesystem::remove(path);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].face_id, 2);
  EXPECT_EQ(rows[0].frame, 12);
  EXPECT_EQ(track_csv_header(3, true).substr(track_csv_header(3).size()), ",face_id");
}

TEST(TrackOutput, AJsonLineNamesItsSource) {
  const auto j = nlohmann::json::parse(track_json_line(sample_row(), "talk.mp4"));
  EXPECT_EQ(j.at("source"), "talk.mp4");
  EXPECT_EQ(j.at("face_id"), 2);
  EXPECT_EQ(j.at("frame"), 12);
}

TEST(TrackOutput, NamesAreEscapedAndNonFiniteNumbersAreNull) {
  TrackRow row = sample_row();
  row.state[3] = std::nanf("");
  row.vertices_in_image[1].x() = INFINITY;
  const auto j = nlohmann::json::parse(track_json_line(row, "a \"b\"\\c\n.mp4"));
  EXPECT_EQ(j.at("source"), "a \"b\"\\c\n.mp4");
  EXPECT_TRUE(j.at(std::string(kPoseNames[3])).is_null());
  EXPECT_TRUE(j.at("x")[1].is_null());
}

}  // namespace
}  // namespace face
