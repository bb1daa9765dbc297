// JSON lines (docs/CONTRACT.md) against TRACK.csv: the same fields under the
// CSV's column names, every number the float the CSV row holds, the vertices
// as two arrays, and valid JSON (nlohmann's parser) where the CSV would print
// nan or inf.
#include "io/track_jsonl.h"

#include "io/track_csv.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace face {
namespace {

TrackRow awkward_row() {
  TrackRow row;
  row.frame = 41;
  row.timestamp = 41 / 29.97;
  row.success = false;
  row.confidence = 0.123456789f;
  for (int k = 0; k < kStateSize; ++k) row.state[k] = 1.0f / static_cast<float>(k + 3) - 0.2f * static_cast<float>(k);
  for (int v = 0; v < 5; ++v) row.vertices_in_image.emplace_back(100.0f / 3.0f + static_cast<float>(v), -7.25f * static_cast<float>(v));
  return row;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  for (std::string field; std::getline(in, field, ',');) fields.push_back(field);
  return fields;
}

TEST(TrackJsonl, HoldsTheCsvRowUnderItsColumnNames) {
  TrackRow row = awkward_row();
  row.face_id = 3;
  const std::string line = track_json_line(row);
  ASSERT_FALSE(line.empty());
  EXPECT_EQ(line.find('\n'), std::string::npos) << "one line, without its newline";
  const nlohmann::json object = nlohmann::json::parse(line);

  const auto names = split(track_csv_header(5, /*face_ids=*/true));
  std::string csv = track_csv_row(row, /*face_ids=*/true);
  csv.pop_back();
  const auto fields = split(csv);
  ASSERT_EQ(names.size(), fields.size());
  for (size_t k = 0; k < names.size(); ++k) {
    const std::string& name = names[k];
    if (name == "success") {
      EXPECT_EQ(object.at(name).get<int>(), std::stoi(fields[k]));
    } else if (name.rfind("x_", 0) == 0 || name.rfind("y_", 0) == 0) {
      const size_t v = std::stoul(name.substr(2));
      EXPECT_EQ(object.at(name.substr(0, 1)).at(v).get<float>(), std::stof(fields[k])) << name;
    } else if (name == "frame" || name == "face_id") {
      EXPECT_EQ(object.at(name).get<int>(), std::stoi(fields[k]));
    } else {
      EXPECT_EQ(object.at(name).get<double>(), std::stod(fields[k])) << name;
    }
  }
  EXPECT_EQ(object.at("x").size(), 5u);
  EXPECT_EQ(object.at("y").size(), 5u);
  // The fields named, and no others (no source given): TRACK.csv's less the vertex columns, plus x and y.
  EXPECT_EQ(object.size(), 4 + kStateSize + 3u);
  // The numbers are printed as the CSV prints them.
  EXPECT_NE(line.find("\"confidence\":" + fields[3] + ","), std::string::npos) << line;
}

TEST(TrackJsonl, WritesNonFiniteNumbersAsNull) {
  TrackRow row = awkward_row();
  row.state[kRy] = std::numeric_limits<float>::quiet_NaN();
  row.vertices_in_image[2].y() = std::numeric_limits<float>::infinity();
  const nlohmann::json object = nlohmann::json::parse(track_json_line(row));
  EXPECT_TRUE(object.at("pose_Ry").is_null());
  EXPECT_TRUE(object.at("y").at(2).is_null());
  EXPECT_EQ(object.at("y").at(1).get<float>(), -7.25f);
}

}  // namespace
}  // namespace face
